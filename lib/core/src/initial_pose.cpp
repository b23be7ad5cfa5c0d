#include "lanegeo/core/initial_pose.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lanegeo::core {

namespace {

double halfWidth(double variance, double sigmas, double lo, double hi) {
  const double v = variance > 0.0 ? variance : 0.0;  // also NaN -> 0
  return std::clamp(sigmas * std::sqrt(v), lo, hi);
}

}  // namespace

std::string initialPoseProblem(const InitialPose& initial) {
  if (!initial.pose.isFinite()) return "pose is not finite";
  if (!initial.odometry.isFinite()) return "odometry pose is not finite";
  if (!initial.covariance.allFinite()) return "covariance is not finite";
  return "";
}

void validateInitialPoseSearch(const InitialPoseSearch& s) {
  const auto require = [](bool ok, const char* field, const char* what) {
    if (!ok) throw std::invalid_argument(std::string(field) + " " + what);
  };
  require(std::isfinite(s.sigmas) && s.sigmas > 0.0, "initial_pose.search_sigmas", "must be > 0");
  require(std::isfinite(s.min_translation_m) && s.min_translation_m >= 0.0, "initial_pose.min_search_m",
          "must be >= 0");
  require(std::isfinite(s.max_translation_m) && s.max_translation_m >= s.min_translation_m,
          "initial_pose.max_search_m", "must be >= initial_pose.min_search_m");
  require(std::isfinite(s.min_yaw_rad) && s.min_yaw_rad >= 0.0, "initial_pose.min_search_yaw_rad",
          "must be >= 0");
  require(std::isfinite(s.max_yaw_rad) && s.max_yaw_rad >= s.min_yaw_rad, "initial_pose.max_search_yaw_rad",
          "must be >= initial_pose.min_search_yaw_rad");
}

SearchArea initialPoseSearchArea(const InitialPose& initial, const InitialPoseSearch& s) {
  const Eigen::Matrix2d r = initial.pose.rotation();
  const Eigen::Matrix2d c = r.transpose() * initial.covariance.topLeftCorner<2, 2>() * r;
  return {halfWidth(c(0, 0), s.sigmas, s.min_translation_m, s.max_translation_m),
          halfWidth(c(1, 1), s.sigmas, s.min_translation_m, s.max_translation_m),
          halfWidth(initial.covariance(2, 2), s.sigmas, s.min_yaw_rad, s.max_yaw_rad)};
}

}  // namespace lanegeo::core
