#include "lanegeo/core/dc_sac.hpp"

#include "frame2.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace lanegeo::core {

namespace {

using detail::Frame2;
using Clock = std::chrono::steady_clock;

bool insideArea(const Pose2& d, const SearchArea& a) {
  return std::abs(d.x) <= a.x_m && std::abs(d.y) <= a.y_m && std::abs(d.yaw) <= a.yaw_rad;
}

/// Truncated score (sum, m²) of `pose` over `subset`; stops once the sum exceeds `bound`.
/// `inliers`: subset points within τ (complete only when the sum stayed within the bound).
double truncatedSum(const std::vector<DalmrPoint>& det, const std::vector<std::uint32_t>& subset,
                    const LocalMap& local, const Pose2& pose, double tau, double bound, double min_abs_cos,
                    std::size_t* inliers) {
  const Eigen::Matrix2d r = pose.rotation();
  const Eigen::Vector2d t = pose.translation();
  const double tau2 = tau * tau;
  double sum = 0.0;
  std::size_t within = 0;
  for (const std::uint32_t k : subset) {
    double d2 = tau2;
    const Eigen::Vector2d p = r * det[k].position + t;
    const Eigen::Vector2d tangent = r * det[k].tangent;
    if (local.nearest(p, det[k].weighted_delta_angle_m, det[k].type, tau, &d2, &tangent, min_abs_cos) < 0) d2 = tau2;
    if (d2 < tau2) ++within;
    sum += std::min(d2, tau2);
    if (sum > bound) break;
  }
  *inliers = within;
  return sum;
}

/// Map candidates of detection point d: inside the disc Φ allows, compatible tangent and Δα.
/// `min_dot`: cos(min(1.5, θ_max + tangent tolerance)). Returns how many there were before
/// the random subset of max_candidates_per_point.
std::size_t candidates(const DalmrPoint& d, const LocalMap& local, const Frame2& predicted, double min_dot,
                       const SearchArea& area, const DcSacConfig& cfg, Xoshiro256ss& rng,
                       std::vector<std::uint32_t>& out) {
  out.clear();
  // |R_Δ d + t_Δ - d| ≤ |t_Δ| + |d| θ_max bounds where x̄⊕ΔT can put d (θ ≤ 2 sin(θ/2)).
  const double radius = std::hypot(area.x_m, area.y_m) + d.position.norm() * area.yaw_rad +
                        cfg.inlier_threshold_m;
  local.within(predicted.transform(d.position), radius, out);
  const Eigen::Vector2d world_tangent = predicted.r * d.tangent;
  std::size_t kept = 0;
  for (const std::uint32_t k : out) {
    const DalmrPoint& l = local.point(k);
    if (std::abs(l.tangent.dot(world_tangent)) < min_dot) continue;
    if (std::abs(l.weighted_delta_angle_m - d.weighted_delta_angle_m) > cfg.pair_tolerance_m)
      continue;
    if (!typesCompatible(l.type, d.type)) continue;
    out[kept++] = k;
  }
  out.resize(kept);
  if (out.size() > cfg.max_candidates_per_point) {  // random subset, partial Fisher-Yates
    for (std::size_t i = 0; i < cfg.max_candidates_per_point; ++i)
      std::swap(out[i], out[i + uniformIndex(rng, out.size() - i)]);
    out.resize(cfg.max_candidates_per_point);
  }
  return kept;
}

/// Damped Gauss-Newton on point-to-line errors of the inliers of `delta` (vehicle frame of x̄).
Pose2 refit(const std::vector<DalmrPoint>& det, const LocalMap& local, const Pose2& predicted,
            Pose2 delta, const DcSacConfig& cfg, std::vector<Association>& assoc) {
  const Frame2 inv(predicted.inverse());
  const Eigen::Matrix2d rp_t = predicted.rotation().transpose();
  for (std::size_t it = 0; it < cfg.refit_iterations; ++it) {
    associateNearest(det, local, predicted.compose(delta), cfg.inlier_threshold_m, nullptr,
                     associationMinAbsCos(cfg), assoc);
    if (assoc.size() < 3) break;
    const Eigen::Matrix2d r = delta.rotation();
    Eigen::Matrix2d dr;  // dR/dθ
    dr << -std::sin(delta.yaw), -std::cos(delta.yaw), std::cos(delta.yaw), -std::sin(delta.yaw);
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    for (const Association& a : assoc) {
      const Eigen::Vector2d n = rp_t * a.normal;                                   // x̄ frame
      const Eigen::Vector2d l = inv.transform(a.landmark);                         // x̄ frame
      const Eigen::Vector2d d = det[a.detection].position;
      const double res = n.dot(r * d + delta.translation() - l);
      const Eigen::Vector3d j(n.x(), n.y(), n.dot(dr * d));
      h += j * j.transpose();
      g += j * res;
    }
    // Damping: straight roads leave the along-track direction unobserved; λ keeps it put.
    h += (1e-6 + 1e-3 * h.trace() / 3.0) * Eigen::Matrix3d::Identity();
    const Eigen::Vector3d step = -h.ldlt().solve(g);
    if (!step.allFinite()) break;
    delta = {delta.x + step.x(), delta.y + step.y(), normalizeAngle(delta.yaw + step.z())};
    if (step.head<2>().norm() < 1e-4 && std::abs(step.z()) < 1e-5) break;
  }
  return delta;
}

}  // namespace

namespace {

/// The yaw of twoPointTransform (sign-safe atan2 of cross and dot), wrapped.
double twoPointYaw(const Eigen::Vector2d& d_a, const Eigen::Vector2d& d_b, const Eigen::Vector2d& l_a,
                   const Eigen::Vector2d& l_b) {
  const Eigen::Vector2d u = d_b - d_a, v = l_b - l_a;
  return normalizeAngle(std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v)));
}

/// False when the yaw of twoPointYaw is certainly beyond `tan_bound` = tan(θ_max) (θ_max <
/// π/2), without its atan2: cross > dot · tan(θ_max) (a margin of 1e-9 relative keeps
/// every pair the atan2 test would keep, so the decisions are the same).
bool yawMayBeWithin(const Eigen::Vector2d& d_a, const Eigen::Vector2d& d_b, const Eigen::Vector2d& l_a,
                    const Eigen::Vector2d& l_b, double tan_bound) {
  const Eigen::Vector2d u = d_b - d_a, v = l_b - l_a;
  const double dot = u.dot(v), cross = u.x() * v.y() - u.y() * v.x();
  return !(dot < 0.0 || std::abs(cross) > dot * tan_bound * (1.0 + 1e-9));
}

/// The translation of twoPointTransform for that yaw: midpoint onto midpoint.
Pose2 twoPointWithYaw(double yaw, const Eigen::Vector2d& d_a, const Eigen::Vector2d& d_b,
                      const Eigen::Vector2d& l_a, const Eigen::Vector2d& l_b) {
  Pose2 out{0.0, 0.0, yaw};
  const Eigen::Vector2d t = 0.5 * (l_a + l_b) - out.rotation() * (0.5 * (d_a + d_b));
  out.x = t.x();
  out.y = t.y();
  return out;
}

}  // namespace

Pose2 twoPointTransform(const Eigen::Vector2d& d_a, const Eigen::Vector2d& d_b,
                        const Eigen::Vector2d& l_a, const Eigen::Vector2d& l_b) {
  return twoPointWithYaw(twoPointYaw(d_a, d_b, l_a, l_b), d_a, d_b, l_a, l_b);
}

DcSacResult runDcSac(const std::vector<DalmrPoint>& det, const LocalMap& local,
                     const Pose2& predicted, const SearchArea& area, const DcSacConfig& cfg,
                     Xoshiro256ss& rng) {
  DcSacWorkspace ws;
  return runDcSac(det, local, predicted, area, cfg, rng, ws);
}

DcSacResult runDcSac(const std::vector<DalmrPoint>& det, const LocalMap& local,
                     const Pose2& predicted, const SearchArea& area, const DcSacConfig& cfg,
                     Xoshiro256ss& rng, DcSacWorkspace& ws) {
  DcSacResult result;
  runDcSac(det, local, predicted, area, cfg, rng, ws, result);
  return result;
}

void runDcSac(const std::vector<DalmrPoint>& det, const LocalMap& local, const Pose2& predicted,
              const SearchArea& area, const DcSacConfig& cfg, Xoshiro256ss& rng, DcSacWorkspace& ws,
              DcSacResult& result) {
  std::vector<Association> buffer = std::move(result.associations);  // capacity kept
  result = DcSacResult{};
  buffer.clear();
  result.associations = std::move(buffer);
  const double tau = cfg.inlier_threshold_m;
  const double min_cos = associationMinAbsCos(cfg);
  if (det.empty() || local.empty()) return;
  result.hypotheses_tried = 1;  // the identity
  const auto search_start = Clock::now();
  if (!area.isZero() && det.size() >= 2) {
    const auto& start = search_start;
    std::vector<std::uint32_t>& subset = ws.subset;
    subset.resize(det.size());
    for (std::size_t k = 0; k < det.size(); ++k) subset[k] = static_cast<std::uint32_t>(k);
    const std::size_t n_score = std::min(cfg.score_points, det.size());
    for (std::size_t i = 0; i < n_score; ++i)
      std::swap(subset[i], subset[i + uniformIndex(rng, det.size() - i)]);
    subset.resize(n_score);
    std::size_t best_inliers = 0;
    double best_sum = truncatedSum(det, subset, local, predicted, tau,
                                   std::numeric_limits<double>::infinity(), min_cos, &best_inliers);
    Pose2 best;  // identity
    // Adaptive stop: w² Σ u_s of the map pairs drawn against -ln(1 - confidence).
    const bool adaptive = cfg.stop_confidence > 0.0 && cfg.stop_confidence < 1.0;
    const double stop_evidence = adaptive ? -std::log1p(-cfg.stop_confidence) : 0.0;
    const double inv_subset = 1.0 / static_cast<double>(n_score);
    double evidence = 0.0;  // Σ u_s over the map pairs drawn
    std::size_t drawn = 0;
    const auto confident = [&] {
      if (!adaptive || drawn < cfg.stop_min_pairs) return false;
      const double w = static_cast<double>(best_inliers) * inv_subset;
      result.stopped_confident = w * w * evidence >= stop_evidence;
      return result.stopped_confident;
    };
    std::vector<std::uint32_t>&cand_a = ws.cand_a, &cand_b = ws.cand_b, &compatible = ws.compatible;
    const Frame2 frame(predicted);
    const Frame2 inv(predicted.inverse());
    const double min_dot = std::cos(std::min(1.5, area.yaw_rad + cfg.tangent_tolerance_rad));
    const bool yaw_pretest = area.yaw_rad < 1.5;
    const double tan_yaw = yaw_pretest ? std::tan(area.yaw_rad) : 0.0;
    const double cos_parallel = std::cos(0.5);  // ≈ 29°: pairs below are "parallel"
    const std::size_t max_samples = 4 * cfg.max_hypotheses + 16;  // bounds empty samples too
    for (std::size_t sample = 0; sample < max_samples; ++sample) {
      if (result.hypotheses_tried >= cfg.max_hypotheses || confident()) break;
      if (cfg.time_budget_ms > 0.0 && (sample & 7U) == 7U &&
          std::chrono::duration<double, std::milli>(Clock::now() - start).count() >
              cfg.time_budget_ms) {
        result.time_budget_hit = true;
        break;
      }
      const std::size_t a = uniformIndex(rng, det.size());
      std::size_t b = det.size();
      for (int attempt = 0; attempt < 8; ++attempt) {
        const std::size_t c = uniformIndex(rng, det.size());
        if ((det[c].position - det[a].position).norm() < cfg.min_pair_distance_m) continue;
        b = c;
        if (std::abs(det[c].tangent.dot(det[a].tangent)) < cos_parallel) break;
      }
      if (b == det.size()) continue;
      const std::size_t n_a = candidates(det[a], local, frame, min_dot, area, cfg, rng, cand_a);
      if (cand_a.empty()) continue;
      candidates(det[b], local, frame, min_dot, area, cfg, rng, cand_b);
      if (cand_b.empty()) continue;
      const double d_ab = std::sqrt(dalmrDistanceSquared(
          det[a].position, det[a].weighted_delta_angle_m, det[b].position,
          det[b].weighted_delta_angle_m));
      for (std::size_t m = 0; m < cfg.map_pairs_per_sample; ++m) {
        if (result.hypotheses_tried >= cfg.max_hypotheses || confident()) break;
        const DalmrPoint& la = local.point(cand_a[uniformIndex(rng, cand_a.size())]);
        compatible.clear();
        // | ‖l_a - l_b‖ - d_ab | ≤ tol, compared in squares (no sqrt per candidate).
        const double lo = std::max(0.0, d_ab - cfg.pair_tolerance_m), hi = d_ab + cfg.pair_tolerance_m;
        const double lo2 = lo * lo, hi2 = hi * hi;
        for (const std::uint32_t k : cand_b) {
          const DalmrPoint& lb = local.point(k);
          const double l2 = dalmrDistanceSquared(la.position, la.weighted_delta_angle_m, lb.position,
                                                 lb.weighted_delta_angle_m);
          if (l2 >= lo2 && l2 <= hi2) compatible.push_back(k);
        }
        if (compatible.empty()) continue;
        const DalmrPoint& lb = local.point(compatible[uniformIndex(rng, compatible.size())]);
        // u_s: the chance that l_a and l_b are the right ones (|C_b| for this l_a). A pair
        // drawn counts whether or not it is scored: one outside Φ was not the right one.
        evidence += 1.0 / (static_cast<double>(n_a) * static_cast<double>(compatible.size()));
        ++drawn;
        const Eigen::Vector2d la_x = inv.transform(la.position), lb_x = inv.transform(lb.position);
        // The yaw first: a pair it rules out costs no rotation (same test as insideArea's).
        if (yaw_pretest && !yawMayBeWithin(det[a].position, det[b].position, la_x, lb_x, tan_yaw)) continue;
        const double yaw = twoPointYaw(det[a].position, det[b].position, la_x, lb_x);
        if (!(std::abs(yaw) <= area.yaw_rad)) continue;
        const Pose2 delta = twoPointWithYaw(yaw, det[a].position, det[b].position, la_x, lb_x);
        if (!insideArea(delta, area)) continue;
        ++result.hypotheses_tried;
        std::size_t inliers = 0;
        const double sum =
            truncatedSum(det, subset, local, predicted.compose(delta), tau, best_sum, min_cos, &inliers);
        if (sum < best_sum) {
          best_sum = sum;
          best = delta;
          best_inliers = inliers;
        }
      }
    }
    result.correction = best;
    result.pairs_drawn = drawn;
  }
  const auto refit_start = Clock::now();
  result.search_ms = std::chrono::duration<double, std::milli>(refit_start - search_start).count();
  double score = 1.0;
  associateNearest(det, local, predicted.compose(result.correction), tau, &score, min_cos, result.associations);
  if (!area.isZero() && result.associations.size() >= 3) {
    const Pose2 refined = refit(det, local, predicted, result.correction, cfg, ws.refit_assoc);
    double refined_score = 1.0;
    associateNearest(det, local, predicted.compose(refined), tau, &refined_score, min_cos, ws.refit_assoc);
    if (insideArea(refined, area) && refined_score <= score) {
      result.correction = refined;
      std::swap(result.associations, ws.refit_assoc);
      score = refined_score;
      result.refined = true;
    }
  }
  result.score = score;
  result.inliers = result.associations.size();
  result.refit_ms = std::chrono::duration<double, std::milli>(Clock::now() - refit_start).count();
  if (!area.isZero()) {
    const Pose2& c = result.correction;
    result.at_search_bound = (area.x_m > 0.0 && std::abs(c.x) >= 0.95 * area.x_m) ||
                             (area.y_m > 0.0 && std::abs(c.y) >= 0.95 * area.y_m) ||
                             (area.yaw_rad > 0.0 && std::abs(c.yaw) >= 0.95 * area.yaw_rad);
  }
}

}  // namespace lanegeo::core
