// Ground truth from a route: a speed profile (limits, curves, junction stops, acceleration
// bounds) integrated in time and sampled at the frame rate.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "lanegeo/core/se2.hpp"
#include "lanegeo/sim/drive_config.hpp"
#include "lanegeo/sim/route.hpp"

namespace lanegeo::sim {

struct Trajectory {
  std::vector<core::StampedPose> poses;  // stamps start_stamp_s + k / frame_rate_hz
  std::vector<double> speed_mps;         // per pose
  double duration_s = 0.0;
  int junction_stops = 0;
};

/// Speed along the path (arc-length step config.path_step_m):
///   v(s) <= min(limit(lane), max(min_speed, sqrt(a_lat / |kappa(s)|))),  v = 0 at the start,
///   the end and at junction stops; then the forward pass v_{i+1}^2 <= v_i^2 + 2 a_acc ds and the
///   backward pass v_i^2 <= v_{i+1}^2 + 2 a_dec ds. Time from dt = 2 ds / (v_i + v_{i+1}).
/// The yaw follows the (lightly smoothed) path tangent.
Trajectory timeTrajectory(const PlannedRoute& route, const SpeedProfileConfig& config,
                          const std::unordered_map<std::uint64_t, double>& lane_speed_limits_mps,
                          double frame_rate_hz, double start_stamp_s, std::uint64_t seed);

}  // namespace lanegeo::sim
