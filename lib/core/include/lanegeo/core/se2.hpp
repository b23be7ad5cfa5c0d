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

/// Pose as the 3-vector (x, y, yaw) the solvers use.
inline Eigen::Vector3d toVector(const Pose2& p) { return {p.x, p.y, p.yaw}; }
inline Pose2 fromVector(const Eigen::Vector3d& v) { return {v.x(), v.y(), normalizeAngle(v.z())}; }

/// Left Jacobian factor V(theta) of SE(2): t = V(theta) * rho (rho = translational tangent).
inline Eigen::Matrix2d se2V(double theta) {
  double a = 1.0, b = 0.0;  // sin(theta)/theta, (1 - cos(theta))/theta
  if (std::abs(theta) > 1e-9) {
    a = std::sin(theta) / theta;
    b = (1.0 - std::cos(theta)) / theta;
  } else {
    b = 0.5 * theta;  // series of (1 - cos t)/t around 0
  }
  Eigen::Matrix2d v;
  v << a, -b, b, a;
  return v;
}

/// Exponential map se(2) -> SE(2): tangent (rho_x, rho_y, theta).
inline Pose2 expSE2(const Eigen::Vector3d& xi) {
  const Eigen::Vector2d t = se2V(xi.z()) * xi.head<2>();
  return {t.x(), t.y(), normalizeAngle(xi.z())};
}

/// Logarithm SE(2) -> se(2), inverse of expSE2 for yaw in (-pi, pi].
inline Eigen::Vector3d logSE2(const Pose2& p) {
  const double theta = normalizeAngle(p.yaw);
  const Eigen::Matrix2d v = se2V(theta);  // [a -b; b a]: inverse = [a b; -b a] / (a² + b²)
  const double a = v(0, 0), b = v(1, 0), det = a * a + b * b;
  const Eigen::Vector2d t = p.translation();
  const Eigen::Vector2d rho((a * t.x() + b * t.y()) / det, (-b * t.x() + a * t.y()) / det);
  return {rho.x(), rho.y(), theta};
}

/// A pose with its time stamp (seconds, the dataset's clock).
struct StampedPose {
  double stamp = 0.0;  // s
  Pose2 pose;
};

}  // namespace lanegeo::core
