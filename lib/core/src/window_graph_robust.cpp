// WindowGraph's robust back-ends that need more than one solve or an outside decision:
// GNC-TLS (gnc_tls.hpp) and the inlier selector of convex_relaxation (window_inliers.hpp).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "lanegeo/core/gnc_tls.hpp"
#include "lanegeo/core/window_graph.hpp"

namespace lanegeo::core {

void WindowGraph::solveGnc(GraphSolveSummary& s) {
  // GNC-TLS (gnc_tls.hpp): μ runs from gncInitialMu up by gnc_mu_factor to gnc_final_mu,
  // then one last stage with the TLS weights themselves (μ = ∞, binary). It stops earlier
  // once every weight is binary: those are then the TLS weights at the current estimate.
  // A stage whose weights differ by less than kGncResolveWeightChange from those of the last
  // solve keeps that solve's estimate (the solution is a smooth function of the weights; the
  // many stages where only a few weights creep would otherwise each cost a full solve).
  // Marking ends keep weight 1 (they have their own loss, see detail::LandmarkLoss).
  constexpr double kGncResolveWeightChange = 0.02;
  std::vector<double> solved;  // weights of the last solve, in landmark order
  for (Frame& f : frames_)
    for (GraphLandmark& lm : f.landmarks) {
      lm.gnc_weight = 1.0;
      solved.push_back(1.0);
    }
  const double c2 = config_.gnc_noise_bound_sigma * config_.gnc_noise_bound_sigma;
  s.final_cost = solveOnce(&s.iterations, &s.usable);  // non-robust start (μ → 0 limit)
  double max_r2 = 0.0;
  for (const Frame& f : frames_)
    for (const GraphLandmark& lm : f.landmarks)
      if (!lm.point_to_point)
        max_r2 = std::max(max_r2, landmarkResidualSq(lm, config_.point_to_line, f.x));
  double mu = gncInitialMu(max_r2, c2);
  // Every residual already below c̄ (μ₀ = ∞): all weights stay 1, the start is the answer.
  const std::size_t stages =
      std::isfinite(mu) ? gncScheduleStages(mu, config_.gnc_final_mu, config_.gnc_mu_factor) + 1 : 0;
  for (std::size_t stage = 0; stage < stages; ++stage) {  // bounded by the schedule
    if (stage + 1 == stages) mu = INFINITY;               // after the final μ: TLS
    double undecided = 0.0;  // Σ w (1 - w): 0 when every weight is binary
    double change = 0.0;     // max |w - w_solved|
    std::size_t i = 0;
    for (Frame& f : frames_)
      for (GraphLandmark& lm : f.landmarks) {
        const std::size_t k = i++;
        if (lm.point_to_point) continue;
        lm.gnc_weight = gncTlsWeight(landmarkResidualSq(lm, config_.point_to_line, f.x), c2, mu);
        undecided += lm.gnc_weight * (1.0 - lm.gnc_weight);
        change = std::max(change, std::abs(lm.gnc_weight - solved[k]));
      }
    ++s.gnc_outer_iterations;
    if (change >= kGncResolveWeightChange || (stage + 1 == stages && change > 0.0)) {
      s.final_cost = solveOnce(&s.iterations, &s.usable);
      i = 0;
      for (const Frame& f : frames_)
        for (const GraphLandmark& lm : f.landmarks) solved[i++] = lm.gnc_weight;
    }
    if (undecided < 1e-9) break;
    mu *= config_.gnc_mu_factor;
  }
}

void WindowGraph::solveSelected(GraphSolveSummary& s) {
  if (!selector_)
    throw std::logic_error("WindowGraph: graph.robust_loss convex_relaxation needs an inlier selector "
                           "(lib/relax; the offline tools lanegeo eval / run set it)");
  WindowView view;
  view.prior_mean = prior_mean_;
  view.prior_information = prior_info_;
  view.config = &config_;
  for (const Frame& f : frames_) view.frames.push_back({f.stamp, f.odometry, f.x, &f.landmarks});
  const InlierSelection sel = selector_->select(view);
  s.relaxed_correspondences = sel.relaxed_correspondences;
  s.relaxation_eigenvalue_ratio = sel.second_eigenvalue_ratio;
  bool fits = sel.usable && sel.poses.size() == frames_.size() && sel.weights.size() == frames_.size();
  for (std::size_t k = 0; fits && k < frames_.size(); ++k)
    fits = sel.weights[k].size() == frames_[k].landmarks.size() && sel.poses[k].allFinite();
  s.relaxation_usable = fits;
  // Not usable: the previous decisions and the current estimate stand (new landmarks keep
  // weight 1, i.e. least squares).
  for (std::size_t k = 0; fits && k < frames_.size(); ++k) {
    Frame& f = frames_[k];
    f.x = Eigen::Vector3d(sel.poses[k].x(), sel.poses[k].y(),
                          f.x.z() + normalizeAngle(sel.poses[k].z() - f.x.z()));
    for (std::size_t l = 0; l < f.landmarks.size(); ++l) f.landmarks[l].gnc_weight = sel.weights[k][l];
  }
  s.final_cost = solveOnce(&s.iterations, &s.usable);
}

}  // namespace lanegeo::core
