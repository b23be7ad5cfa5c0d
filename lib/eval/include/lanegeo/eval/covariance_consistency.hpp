// Whether a covariance tells the truth about an error: the normalised estimation error
// squared (NEES) of the 2-D position and the 95 % ellipse test. For a consistent estimator
// the NEES of a 2-D Gaussian error is chi-square with 2 dof: mean 2, and 95 % of the frames
// inside the ellipse e^T P⁻¹ e <= 5.991.
#pragma once

#include <Eigen/Core>

namespace lanegeo::eval {

/// Chi-square quantile, 2 degrees of freedom, p = 0.95: −2 ln(0.05) = 5.9915.
inline constexpr double kChiSquare2Dof95 = 5.991464547107979;

/// e^T P⁻¹ e of the position error `error` (world frame, m) under `position_covariance`
/// (the 2x2 position block, m²). +inf when P is not finite or not positive definite (an
/// unusable covariance never passes as consistent).
double positionNees(const Eigen::Vector2d& error, const Eigen::Matrix2d& position_covariance);

/// positionNees <= kChiSquare2Dof95.
inline bool insideEllipse95(double nees) { return nees <= kChiSquare2Dof95; }

}  // namespace lanegeo::eval
