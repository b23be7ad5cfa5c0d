// SE(2) poses: the planar rigid transforms the whole method works with.
// World frame: x east, y north, yaw counter-clockwise from x (radians).
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace lanegeo::core {

/// Wraps an angle to (-pi, pi].
inline double normalizeAngle(double a) {
  constexpr double kPi = 3.14159265358979323846;
  if (!std::isfinite(a)) return a;
  a = std::fmod(a, 2.0 * kPi);
  if (a <= -kPi) a += 2.0 * kPi;
  if (a > kPi) a -= 2.0 * kPi;
  return a;
}

/// A planar pose (or rigid transform): translation in metres, yaw in radians.
struct Pose2 {
  double x = 0.0;    // m
  double y = 0.0;    // m
  double yaw = 0.0;  // rad, kept in (-pi, pi] by every operation below

  Eigen::Vector2d translation() const { return {x, y}; }
  Eigen::Matrix2d rotation() const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    Eigen::Matrix2d r;
    r << c, -s, s, c;
    return r;
  }
  /// Maps a point from this pose's local frame to the parent frame: R p + t.
  Eigen::Vector2d transform(const Eigen::Vector2d& p) const {
    return rotation() * p + translation();
  }
  /// this ⊕ other: apply `other` in this pose's frame.
  Pose2 compose(const Pose2& o) const {
    const Eigen::Vector2d t = transform(o.translation());
    return {t.x(), t.y(), normalizeAngle(yaw + o.yaw)};
  }
  Pose2 inverse() const {
    const Eigen::Vector2d t = -(rotation().transpose() * translation());
    return {t.x(), t.y(), normalizeAngle(-yaw)};
  }
  /// this⁻¹ ⊕ other: `other` expressed in this pose's frame.
  Pose2 between(const Pose2& o) const { return inverse().compose(o); }

  bool isFinite() const {
    return std::isfinite(x) && std::isfinite(y) && std::isfinite(yaw);
  }
};

/// A pose with its time stamp (seconds, the dataset's clock).
struct StampedPose {
  double stamp = 0.0;  // s
  Pose2 pose;
};

}  // namespace lanegeo::core
