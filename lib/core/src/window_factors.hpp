// The window graph's factors between frames and on one frame, as functors (residuals.hpp):
// shared by the solve's Ceres problem (window_graph_problem.cpp) and the normal equations of
// the covariance and the marginalisation (window_graph.cpp). Internal to lib/core.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "lanegeo/core/residuals.hpp"
#include "lanegeo/core/se2.hpp"
#include "lanegeo/core/window_graph.hpp"

namespace lanegeo::core::detail {

/// Information of every frame's weak absolute prior at its odometry pose.
inline Eigen::Matrix3d absolutePriorInfo(const WindowGraphConfig& c) {
  const double ixy = 1.0 / (c.absolute_prior_sigma_xy_m * c.absolute_prior_sigma_xy_m);
  const double iyaw = 1.0 / (c.absolute_prior_sigma_yaw_rad * c.absolute_prior_sigma_yaw_rad);
  return Eigen::Vector3d(ixy, ixy, iyaw).asDiagonal();
}

/// Eq. 2 between the odometry poses a and b (their relative motion (t̂_ij, R̂_ij)).
inline OdometryResidual odometryFactor(const Pose2& a, const Pose2& b, const WindowGraphConfig& c) {
  const Pose2 rel = a.between(b);
  const double sigma_t = c.odometry_sigma_translation_m +
                         c.odometry_sigma_translation_per_m * rel.translation().norm();
  return OdometryResidual::fromSigmas(rel.translation(), rel.yaw, sigma_t, c.odometry_sigma_yaw_rad);
}

/// The motion prior over three frames stamped t0 < t1 < t2, when it applies.
inline std::optional<MotionPriorResidual> motionFactor(double t0, double t1, double t2, const WindowGraphConfig& c) {
  const double dt1 = t1 - t0, dt2 = t2 - t1;
  if (c.motion_prior_sigma_accel_mps2 <= 0.0 || dt1 <= 1e-3 || dt2 <= 1e-3) return std::nullopt;
  const double lateral = c.motion_prior_sigma_lateral_mps2 > 0.0 ? c.motion_prior_sigma_lateral_mps2
                                                                 : c.motion_prior_sigma_accel_mps2;
  return MotionPriorResidual(dt1, dt2, c.motion_prior_sigma_accel_mps2, lateral);
}

/// A landmark that goes into its frame's LineSet (line_set_residual.hpp): point-to-line,
/// without a loss (compress_line_landmarks).
inline bool inLineSet(const GraphLandmark& lm, const WindowGraphConfig& c) {
  return c.compress_line_landmarks && c.point_to_line && c.robust_loss == RobustLoss::None && !lm.point_to_point;
}

/// The non-holonomic prior between frames at t0 and t1; `spread`: as the published
/// covariance's spread M counts it (window_graph.hpp, report_residual_scale), its whitened
/// Jacobian times σ_r / σ (σ_r = nonholonomic_report_sigma_mps, the slip the car has, σ what
/// the solve allows), so built with σ² / σ_r in place of σ; none when σ_r is 0.
inline std::optional<NonholonomicResidual> nonholonomicFactor(double t0, double t1, const WindowGraphConfig& c,
                                                             bool spread = false) {
  const double dt = t1 - t0;
  const double sigma = c.nonholonomic_sigma_mps;
  if (sigma <= 0.0 || dt <= 1e-3) return std::nullopt;
  if (!spread) return NonholonomicResidual(dt, sigma);
  const double report = std::min(c.nonholonomic_report_sigma_mps, sigma);
  if (!(report > 0.0)) return std::nullopt;
  return NonholonomicResidual(dt, sigma * sigma / report);
}

}  // namespace lanegeo::core::detail
