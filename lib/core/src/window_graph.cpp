#include "lanegeo/core/window_graph.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <ceres/ceres.h>
#include <cmath>
#include <memory>
#include <optional>

#include "lanegeo/core/line_set_residual.hpp"
#include "lanegeo/core/residuals.hpp"
#include "step_clock.hpp"
#include "window_factors.hpp"
#include "window_normal_equations.hpp"

namespace lanegeo::core {

double landmarkResidualSq(const GraphLandmark& lm, bool point_to_line, const Eigen::Vector3d& x) {
  const Eigen::Vector2d e = landmarkError(lm.detection, lm.landmark, x.data(), std::cos(x[2]), std::sin(x[2]));
  if (point_to_line && !lm.point_to_point) {
    const Eigen::Vector2d n = lm.normal.normalized();
    const double r = n.dot(e);
    return r * r / std::max(n.dot(lm.covariance * n), 1e-8);
  }
  return e.dot(lm.covariance.inverse() * e);
}

void WindowGraph::clear() {
  frames_.clear();
  newest_covariance_ = Eigen::Matrix3d::Identity();
}

Pose2 WindowGraph::pose(std::size_t k) const { return fromVector(frames_[k].x); }
Pose2 WindowGraph::newestPose() const { return frames_.empty() ? Pose2{} : pose(frames_.size() - 1); }

void WindowGraph::addFrame(double stamp, const Pose2& odometry, const Pose2& initial_estimate,
                           const std::vector<GraphLandmark>& landmarks) {
  if (frames_.empty()) {
    // Gauge: the first pose is anchored at its odometry pose with the odometry's global
    // uncertainty; landmarks take over as soon as they are associated.
    prior_mean_ = toVector(odometry);
    prior_info_ = Eigen::Vector3d(1.0 / std::pow(config_.initial_sigma_xy_m, 2),
                                  1.0 / std::pow(config_.initial_sigma_xy_m, 2),
                                  1.0 / std::pow(config_.initial_sigma_yaw_rad, 2))
                      .asDiagonal();
  }
  const std::size_t n = std::max<std::size_t>(config_.window_frames, 2);
  frames_.reserve(n + 1);
  const double previous_yaw = frames_.empty() ? 0.0 : frames_.back().x.z();
  // A reused slot (SlotRing): every field is set here; the landmarks' vector keeps its
  // capacity, so a full window adds a frame without allocating.
  Frame& f = frames_.pushSlot();
  f.stamp = stamp;
  f.odometry = odometry;
  f.x = toVector(initial_estimate);
  f.landmarks.assign(landmarks.begin(), landmarks.end());
  f.blocks = Blocks{};
  LineSet lines(f.x.head<2>());  // reference: the frame's first estimate
  for (const GraphLandmark& lm : f.landmarks) {
    if (!detail::inLineSet(lm, config_)) continue;
    const Eigen::Vector2d unit = lm.normal.normalized();
    lines.add(lm.detection, lm.landmark, unit, lineSigma(unit, lm.covariance));
  }
  f.lines.valid = lines.size() > 0;
  if (f.lines.valid) {
    f.lines.s = lines.factor();
    f.lines.origin = lines.origin();
  }
  // Keep θ continuous with the previous estimate so that differences never wrap.
  if (frames_.size() > 1) f.x.z() = previous_yaw + normalizeAngle(f.x.z() - previous_yaw);
  while (frames_.size() > n) marginalizeOldest();  // bounded: one pass per excess frame
}

void WindowGraph::marginalizeOldest() {
  Frame& f1 = frames_[0];
  Frame& f2 = frames_[1];
  // The factors that touch x1 only: its prior, its landmarks, the odometry and non-holonomic priors x1 -> x2 (the
  // motion prior's factor on it is dropped, see WindowGraphConfig).
  detail::NormalEquations ne(2, scratch_h_, &scratch_b_);
  ne.addPosePrior(0, prior_mean_, prior_info_, f1.x);
  ne.addPosePrior(0, toVector(f1.odometry), detail::absolutePriorInfo(config_), f1.x);
  if (f1.lines.valid) detail::addLineSet(ne, 0, f1.lines.s, f1.lines.origin, f1.x);
  detail::addLandmarks(ne, 0, f1.landmarks, config_, f1.x, nullptr, f1.lines.valid);
  detail::addOdometry(ne, 0, detail::odometryFactor(f1.odometry, f2.odometry, config_), f1.x, f2.x);
  if (const auto nh = detail::nonholonomicFactor(f1.stamp, f2.stamp, config_))
    detail::addNonholonomic(ne, 0, *nh, f1.x, f2.x);
  const Eigen::MatrixXd& h = scratch_h_;
  const Eigen::VectorXd& b = scratch_b_;
  const Eigen::Vector3d x2 = f2.x;
  const Eigen::Matrix3d h11 = h.topLeftCorner<3, 3>() + 1e-9 * Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d h12 = h.topRightCorner<3, 3>();
  const Eigen::Matrix3d h22 = h.bottomRightCorner<3, 3>();
  const Eigen::Matrix3d h11_inv = h11.inverse();
  // Schur complement: Λ = H22 - H21 H11⁻¹ H12, b' = b2 - H21 H11⁻¹ b1; the linearised
  // prior's minimum is x2 - Λ⁻¹ b'.
  Eigen::Matrix3d lambda = h22 - h12.transpose() * h11_inv * h12;
  lambda = 0.5 * (lambda + lambda.transpose()) + 1e-9 * Eigen::Matrix3d::Identity();
  const Eigen::Vector3d b_marg = b.tail<3>() - h12.transpose() * h11_inv * b.head<3>();
  const Eigen::Vector3d shift = lambda.ldlt().solve(b_marg);
  if (lambda.allFinite() && shift.allFinite()) {
    prior_info_ = lambda;
    prior_mean_ = x2 - shift;
  } else {  // numerically broken: keep the old information on the new oldest pose
    prior_mean_ = x2;
  }
  frames_.popFront();
}

GraphSolveSummary WindowGraph::solve() {
  GraphSolveSummary s;
  if (frames_.empty()) return s;
  for (const Frame& f : frames_) s.landmark_residuals += f.landmarks.size();
  const auto t0 = detail::StepClock::now();
  if (config_.robust_loss == RobustLoss::GncTls) {
    solveGnc(s);
  } else if (config_.robust_loss == RobustLoss::ConvexRelaxation) {
    solveSelected(s);
  } else {
    s.final_cost = solveOnce(&s.iterations, &s.usable);
  }
  s.solve_ms = detail::msSince(t0);
  const auto t1 = detail::StepClock::now();
  updateCovariance();
  s.covariance_ms = detail::msSince(t1);
  return s;
}

void WindowGraph::updateCovariance() {
  // The sandwich H⁻¹ M H⁻¹ of the newest pose (window_graph.hpp, report_residual_scale): H
  // of the solve's weights at the solution, M the spread those weights give the noise the
  // factors have (window_normal_equations.hpp, LandmarkSpread), plus the map features'
  // shared offsets.
  const auto n = static_cast<Eigen::Index>(frames_.size());
  scratch_shifts_.clear();
  const double scale = config_.report_residual_scale ? residualScale() : 1.0;
  {
    detail::NormalEquations h(n, scratch_h_, nullptr);
    detail::NormalEquations m(n, scratch_m_, nullptr);
    detail::NormalEquations lines(n, scratch_lines_, nullptr);
    const detail::LandmarkSpread spread{m, lines, std::sqrt(scale), scratch_shifts_};
    accumulateWindow(h, &spread);
  }
  scratch_h_ += scratch_lines_;
  scratch_m_ += scale * scratch_lines_;
  Eigen::MatrixXd& h = scratch_h_;
  h.diagonal().array() += 1e-12;
  // Only the newest pose's rows of H⁻¹: the last three columns of the identity (buffers
  // kept between frames: no allocation while the window's size stays).
  DenseScratch& d = dense_;
  d.rhs.setZero(3 * n, 3);
  d.rhs.bottomRows<3>().setIdentity();
  d.ldlt.compute(h);
  d.cols = d.rhs;
  d.ldlt.solveInPlace(d.cols);  // H⁻¹'s last three columns (H symmetric: its last rows too)
  d.spread.noalias() = scratch_m_ * d.cols;
  Eigen::Matrix3d c = d.cols.transpose() * d.spread;
  addSharedMapOffsets(c);
  if (c.allFinite()) newest_covariance_ = 0.5 * (c + c.transpose());
}

void WindowGraph::addSharedMapOffsets(Eigen::Matrix3d& c) {
  // A map feature drawn off by δ is off by δ for every landmark matched to it, in every
  // frame: the solve's gradient moves by Σ response · δ and the newest pose by u δ,
  // u = Σ (H⁻¹'s rows of the landmark's pose)ᵀ · response, so its covariance gains σ² u uᵀ
  // per feature.
  std::vector<detail::MapShift>& shifts = scratch_shifts_;
  std::sort(shifts.begin(), shifts.end(),
            [](const detail::MapShift& a, const detail::MapShift& b) { return a.key < b.key; });
  const DenseScratch& d = dense_;
  for (std::size_t a = 0; a < shifts.size();) {
    Eigen::Matrix<double, 3, 2> u = Eigen::Matrix<double, 3, 2>::Zero();
    std::size_t b = a;
    for (; b < shifts.size() && shifts[b].key == shifts[a].key; ++b)
      u.noalias() += d.cols.block<3, 3>(3 * shifts[b].block, 0).transpose() * shifts[b].response;
    c.noalias() += shifts[a].sigma_m * shifts[a].sigma_m * u * u.transpose();
    a = b;
  }
}

double WindowGraph::residualScale() {
  std::vector<double>& r2 = scratch_r2_;  // capacity kept between frames
  r2.clear();
  {
    const Frame& f = frames_.back();  // the newest frame's (at most max_landmarks_per_frame)
    const double c = std::cos(f.x.z()), s = std::sin(f.x.z());
    for (const GraphLandmark& lm : f.landmarks) {
      if (lm.point_to_point || !config_.point_to_line) continue;
      const Eigen::Vector2d n = lm.normal.normalized();
      const double r = n.dot(landmarkError(lm.detection, lm.landmark, f.x.data(), c, s)) / lineSigma(n, lm.covariance);
      r2.push_back(r * r);
    }
  }
  if (r2.size() < 10) return 1.0;  // too few to tell
  auto mid = r2.begin() + static_cast<std::ptrdiff_t>(r2.size() / 2);
  std::nth_element(r2.begin(), mid, r2.end());
  return std::max(config_.report_residual_scale_floor, *mid / 0.455);
}

void WindowGraph::setGaugePrior(const Pose2& mean, const Eigen::Matrix3d& covariance) {
  if (frames_.size() != 1) return;
  const double theta = frames_[0].x.z() + normalizeAngle(mean.yaw - frames_[0].x.z());
  prior_mean_ = Eigen::Vector3d(mean.x, mean.y, theta);
  const Eigen::Matrix3d c = 0.5 * (covariance + covariance.transpose());
  const Eigen::LLT<Eigen::Matrix3d> llt(c);
  if (c.allFinite() && llt.info() == Eigen::Success) prior_info_ = llt.solve(Eigen::Matrix3d::Identity());
}

void WindowGraph::applyCorrection(const Pose2& correction) {
  for (Frame& f : frames_) {
    const Pose2 moved = correction.compose(fromVector(f.x));
    f.x = Eigen::Vector3d(moved.x, moved.y, f.x.z() + correction.yaw);
    f.landmarks.clear();
    f.lines.valid = false;
    f.blocks.lines.reset();  // the blocks of the landmarks go with them
    f.blocks.ends.reset();
    f.blocks.single.clear();
  }
  // The prior is re-anchored at the oldest pose as moved, not moved with it: its mean is
  // where the prior was, which is not where the track was. On a young window the prior is
  // the gauge at the first frame's odometry pose (σ graph.initial_sigma_*) and the frames
  // sat metres from it, held there by their landmarks; with those dropped, a moved prior
  // would pull the moved track back onto the odometry's bias (along a straight road, all
  // the way). On a full window the prior is the marginal of the frames gone, whose mean is
  // the oldest pose as it was estimated then (close to its estimate now).
  const Pose2 moved = frames_.empty() ? correction.compose(fromVector(prior_mean_)) : fromVector(frames_[0].x);
  prior_mean_ = frames_.empty() ? Eigen::Vector3d(moved.x, moved.y, prior_mean_.z() + correction.yaw)
                                : frames_[0].x;
  // The prior's information rotates with its mean: Λ' = T Λ Tᵀ, T = diag(R_c, 1).
  Eigen::Matrix3d t = Eigen::Matrix3d::Identity();
  t.topLeftCorner<2, 2>() = correction.rotation();
  prior_info_ = t * prior_info_ * t.transpose();
}

}  // namespace lanegeo::core
