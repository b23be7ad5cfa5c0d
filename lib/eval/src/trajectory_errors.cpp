#include "lanegeo/eval/trajectory_errors.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "lanegeo/eval/covariance_consistency.hpp"

namespace lanegeo::eval {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

void checkTrajectory(const std::vector<core::StampedPose>& trajectory, const char* name) {
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const auto& p = trajectory[i];
    if (!std::isfinite(p.stamp) || !p.pose.isFinite()) {
      throw std::invalid_argument(std::string("evaluateTrajectory: ") + name + " pose " +
                                  std::to_string(i) + " is not finite");
    }
    if (i > 0 && p.stamp < trajectory[i - 1].stamp) {
      throw std::invalid_argument(std::string("evaluateTrajectory: ") + name +
                                  " is not sorted by stamp at pose " + std::to_string(i));
    }
  }
}

/// Index of the ground-truth pose nearest in time to `stamp`, or npos if none is within
/// the tolerance.
std::size_t nearestWithin(const std::vector<core::StampedPose>& gt, double stamp,
                          double tolerance_s) {
  const auto it = std::lower_bound(
      gt.begin(), gt.end(), stamp,
      [](const core::StampedPose& p, double s) { return p.stamp < s; });
  std::size_t best = std::string::npos;
  double best_dt = tolerance_s;
  const auto consider = [&](std::vector<core::StampedPose>::const_iterator c) {
    const double dt = std::abs(c->stamp - stamp);
    if (dt <= best_dt) {
      best_dt = dt;
      best = static_cast<std::size_t>(c - gt.begin());
    }
  };
  if (it != gt.begin()) consider(it - 1);
  if (it != gt.end()) consider(it);
  return best;
}

/// The longest run of consecutive matched frames with |lateral| above the threshold, in s
/// (see the header for where a stretch starts and ends).
double longestLateralExcursion(const std::vector<FrameError>& frames, double threshold_m) {
  double longest = 0.0;
  std::size_t start = frames.size();  // first frame of the open stretch; size(): none
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const bool outside = std::abs(frames[i].lateral_error_m) > threshold_m;
    if (outside && start == frames.size()) start = i;
    if (!outside && start != frames.size()) {
      longest = std::max(longest, frames[i].stamp - frames[start].stamp);
      start = frames.size();
    }
  }
  if (start != frames.size()) longest = std::max(longest, frames.back().stamp - frames[start].stamp);
  return longest;
}

/// Lateral / longitudinal RMSE, the longest excursion and the covariance consistency.
void summarizeDecomposition(TrajectoryErrors& out, const MatchConfig& config, bool with_covariance) {
  double lat2 = 0.0, lon2 = 0.0, nees_sum = 0.0;
  std::size_t inside = 0;
  for (const FrameError& f : out.frames) {
    lat2 += f.lateral_error_m * f.lateral_error_m;
    lon2 += f.longitudinal_error_m * f.longitudinal_error_m;
    nees_sum += f.nees;
    if (insideEllipse95(f.nees)) ++inside;
  }
  out.longest_lateral_excursion_s = longestLateralExcursion(out.frames, config.lateral_excursion_threshold_m);
  if (out.frames.empty()) return;
  const auto n = static_cast<double>(out.frames.size());
  out.lateral_rmse_m = std::sqrt(lat2 / n);
  out.longitudinal_rmse_m = std::sqrt(lon2 / n);
  if (with_covariance) {
    out.nees_mean = nees_sum / n;
    out.ellipse95_share = static_cast<double>(inside) / n;
  }
}

TrajectoryErrors evaluate(const std::vector<core::StampedPose>& estimate,
                          const std::vector<Eigen::Matrix3d>* covariances,
                          const std::vector<core::StampedPose>& groundtruth,
                          const MatchConfig& config) {
  checkTrajectory(estimate, "estimate");
  checkTrajectory(groundtruth, "ground truth");
  TrajectoryErrors out;
  out.estimate_frames = estimate.size();
  out.groundtruth_frames = groundtruth.size();

  // 1. Match by stamp; a ground-truth pose serves one estimate at most (the first).
  std::vector<bool> gt_used(groundtruth.size(), false);
  std::size_t previous_estimate = std::string::npos;
  double squared_sum = 0.0, max_error = 0.0, rpe_t_sum = 0.0, rpe_r_sum = 0.0;
  for (std::size_t e = 0; e < estimate.size(); ++e) {
    const std::size_t g =
        nearestWithin(groundtruth, estimate[e].stamp, config.max_stamp_difference_s);
    if (g == std::string::npos || gt_used[g]) continue;
    gt_used[g] = true;
    FrameError f;
    f.stamp = estimate[e].stamp;
    f.estimate_index = e;
    f.groundtruth_index = g;
    // 2. ATE term: 2-D position error, no alignment.
    const core::Pose2& p = estimate[e].pose;
    const core::Pose2& q = groundtruth[g].pose;
    f.position_error_m = std::hypot(p.x - q.x, p.y - q.y);
    const Eigen::Vector2d error(p.x - q.x, p.y - q.y);
    const Eigen::Vector2d along(std::cos(q.yaw), std::sin(q.yaw));
    f.longitudinal_error_m = error.dot(along);
    f.lateral_error_m = along.x() * error.y() - along.y() * error.x();  // e·(−sin, cos)
    if (covariances) f.nees = positionNees(error, (*covariances)[e].topLeftCorner<2, 2>());
    squared_sum += f.position_error_m * f.position_error_m;
    max_error = std::max(max_error, f.position_error_m);
    // 3. RPE term when the previous estimate frame was matched too.
    if (!out.frames.empty() && previous_estimate + 1 == e) {
      const FrameError& prev = out.frames.back();
      const core::Pose2 est_motion = estimate[prev.estimate_index].pose.between(p);
      const core::Pose2 gt_motion = groundtruth[prev.groundtruth_index].pose.between(q);
      const core::Pose2 err = gt_motion.between(est_motion);  // (G_i⁻¹G_j)⁻¹(P_i⁻¹P_j)
      f.rpe_translation_m = std::hypot(err.x, err.y);
      f.rpe_rotation_deg = std::abs(err.yaw) * kRadToDeg;
      rpe_t_sum += f.rpe_translation_m;
      rpe_r_sum += f.rpe_rotation_deg;
      ++out.rpe_pairs;
    }
    previous_estimate = e;
    out.frames.push_back(f);
  }

  // 4. Summaries.
  out.matched_frames = out.frames.size();
  if (out.matched_frames > 0) {
    out.ate_rmse_m = std::sqrt(squared_sum / static_cast<double>(out.matched_frames));
    out.ate_max_m = max_error;
  }
  if (out.rpe_pairs > 0) {
    out.rpe_translation_mean_m = rpe_t_sum / static_cast<double>(out.rpe_pairs);
    out.rpe_rotation_mean_deg = rpe_r_sum / static_cast<double>(out.rpe_pairs);
  }
  if (out.groundtruth_frames > 0) {
    out.coverage = static_cast<double>(out.matched_frames) /
                   static_cast<double>(out.groundtruth_frames);
  }
  summarizeDecomposition(out, config, covariances != nullptr);
  return out;
}

}  // namespace

TrajectoryErrors evaluateTrajectory(const std::vector<core::StampedPose>& estimate,
                                    const std::vector<core::StampedPose>& groundtruth,
                                    const MatchConfig& config) {
  return evaluate(estimate, nullptr, groundtruth, config);
}

TrajectoryErrors evaluateTrajectory(const std::vector<core::StampedPose>& estimate,
                                    const std::vector<Eigen::Matrix3d>& covariances,
                                    const std::vector<core::StampedPose>& groundtruth,
                                    const MatchConfig& config) {
  if (covariances.size() != estimate.size())
    throw std::invalid_argument("evaluateTrajectory: " + std::to_string(covariances.size()) +
                                " covariances for " + std::to_string(estimate.size()) + " poses");
  return evaluate(estimate, &covariances, groundtruth, config);
}

}  // namespace lanegeo::eval
