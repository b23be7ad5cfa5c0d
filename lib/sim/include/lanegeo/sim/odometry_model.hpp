// The prior ("odometry"): ground truth with a globally wandering bias and a local error.
//   b_x, b_y, b_theta:  first-order Gauss-Markov processes (gauss_markov.hpp), world axes
//   r_i = phi_l r_{i-1} + R(yaw_i) n_i,  n_i ~ N(0, (f d_i)^2 I2),  d_i = |p_i - p_{i-1}|
//   r_theta,i = phi_l r_theta,i-1 + N(0, sigma_theta^2),              phi_l = exp(-dt / tau_l)
//   odometry_i = ( p_i + b_i + r_i ,  yaw_i + b_theta,i + r_theta,i )
// So between consecutive frames the prior's own motion errs by 0.5 % of the distance and
// 0.03 deg (defaults), the local error grows like a random walk over seconds and leaks away
// over tau_l, and globally the prior is off by the bias: metres, slowly changing.
#pragma once

#include <vector>

#include "lanegeo/core/se2.hpp"
#include "lanegeo/sim/noise_config.hpp"
#include "lanegeo/sim/rng.hpp"

namespace lanegeo::sim {

/// Same stamps as `groundtruth`. Throws std::invalid_argument for negative sigmas or
/// non-positive correlation times (naming the field).
std::vector<core::StampedPose> simulateOdometry(const std::vector<core::StampedPose>& groundtruth,
                                                const OdometryNoiseConfig& config, Rng& rng);

/// RMSE of the 2-D position difference of two equally long pose lists (ATE, no alignment).
double positionRmse(const std::vector<core::StampedPose>& a, const std::vector<core::StampedPose>& b);

}  // namespace lanegeo::sim
