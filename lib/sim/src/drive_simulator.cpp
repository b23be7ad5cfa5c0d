#include "lanegeo/sim/drive_simulator.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "lanegeo/sim/detection_model.hpp"
#include "lanegeo/sim/odometry_model.hpp"
#include "lanegeo/sim/route.hpp"
#include "lanegeo/sim/trajectory.hpp"

namespace lanegeo::sim {
namespace {
void require(bool ok, const std::string& field, const std::string& rule, double value) {
  if (!ok || !std::isfinite(value)) {
    throw std::invalid_argument("DriveConfig." + field + ": must be " + rule + ", got " + std::to_string(value));
  }
}
}  // namespace

void validateDriveConfig(const DriveConfig& c) {
  require(c.route.length_km > 0.0 && c.route.length_km <= 10000.0, "route.length_km", "in (0, 10000]",
          c.route.length_km);
  require(c.route.turnaround_search_radius_m >= 0.0, "route.turnaround_search_radius_m", ">= 0",
          c.route.turnaround_search_radius_m);
  require(c.route.successor_join_tolerance_m > 0.0 && c.route.successor_join_tolerance_m <= 10.0,
          "route.successor_join_tolerance_m", "in (0, 10]", c.route.successor_join_tolerance_m);
  require(c.route.successor_max_heading_change_deg > 0.0 && c.route.successor_max_heading_change_deg <= 180.0,
          "route.successor_max_heading_change_deg", "in (0, 180]", c.route.successor_max_heading_change_deg);
  require(c.route.max_lane_steps >= 1, "route.max_lane_steps", ">= 1", c.route.max_lane_steps);
  require(c.route.marked_lane_radius_m >= 0.0 && c.route.marked_lane_radius_m <= 100.0,
          "route.marked_lane_radius_m", "in [0, 100]", c.route.marked_lane_radius_m);
  require(c.route.max_start_attempts >= 1 && c.route.max_start_attempts <= 1000, "route.max_start_attempts",
          "in [1, 1000]", c.route.max_start_attempts);
  const SpeedProfileConfig& s = c.speed;
  require(s.default_speed_limit_mps > 0.0 && s.default_speed_limit_mps < 70.0, "speed.default_speed_limit_mps",
          "in (0, 70)", s.default_speed_limit_mps);
  require(s.max_lateral_accel_mps2 > 0.0, "speed.max_lateral_accel_mps2", "> 0", s.max_lateral_accel_mps2);
  require(s.max_accel_mps2 > 0.0, "speed.max_accel_mps2", "> 0", s.max_accel_mps2);
  require(s.max_decel_mps2 > 0.0, "speed.max_decel_mps2", "> 0", s.max_decel_mps2);
  require(s.min_speed_mps > 0.0, "speed.min_speed_mps", "> 0", s.min_speed_mps);
  require(s.junction_stop_probability >= 0.0 && s.junction_stop_probability <= 1.0,
          "speed.junction_stop_probability", "in [0, 1]", s.junction_stop_probability);
  require(s.junction_stop_min_s >= 0.0 && s.junction_stop_max_s >= s.junction_stop_min_s &&
              s.junction_stop_max_s <= 600.0,
          "speed.junction_stop_min_s", ">= 0 and <= junction_stop_max_s <= 600", s.junction_stop_min_s);
  require(s.path_step_m >= 0.05 && s.path_step_m <= 10.0, "speed.path_step_m", "in [0.05, 10]", s.path_step_m);
  require(s.path_smoothing_half_window_m >= 0.0 && s.path_smoothing_half_window_m <= 50.0,
          "speed.path_smoothing_half_window_m", "in [0, 50]", s.path_smoothing_half_window_m);
  require(c.frame_rate_hz > 0.0 && c.frame_rate_hz <= 1000.0, "frame_rate_hz", "in (0, 1000]", c.frame_rate_hz);
  require(c.start_stamp_s >= 0.0, "start_stamp_s", ">= 0", c.start_stamp_s);
  for (const auto& [id, v] : c.lane_speed_limits_mps) {
    require(v > 0.0 && v < 70.0, "lane_speed_limits_mps[" + std::to_string(id) + "]", "in (0, 70)", v);
  }
}

SimulatedDrive simulateDrive(const io::MapData& map, const DriveConfig& config, std::uint64_t seed) {
  validateDriveConfig(config);
  SimulatedDrive drive;
  drive.map = map;
  drive.dash_patterns = config.dash_patterns;
  // 1. Route over the lane graph; 2. speed profile and ground truth at the frame rate.
  const PlannedRoute route = planRoute(map, config.route, config.speed.junction_min_heading_spread_deg, seed);
  const Trajectory traj = timeTrajectory(route, config.speed, config.lane_speed_limits_mps, config.frame_rate_hz,
                                         config.start_stamp_s, seed);
  drive.groundtruth = traj.poses;
  drive.route_lane_ids = route.lane_ids;
  drive.driven_length_m = route.length_m;
  drive.marked_length_m = route.marked_length_m;
  drive.stopped_early = route.stopped_early;
  drive.turnarounds = route.turnarounds;
  drive.warnings = route.warnings;
  // 3. Prior: biased odometry. 4. Detections from the true pose.
  Rng odo_rng = makeRng(seed, RngStream::Odometry);
  drive.odometry = simulateOdometry(drive.groundtruth, config.noise.odometry, odo_rng);
  const DetectionSimulator detector(drive.map, config.dash_patterns, config.noise.detections, seed);
  Rng det_rng = makeRng(seed, RngStream::Detections);
  drive.detections.reserve(drive.groundtruth.size());
  for (const core::StampedPose& gt : drive.groundtruth) {
    drive.detections.push_back(detector.detect(gt.stamp, gt.pose, det_rng));
  }
  return drive;
}

}  // namespace lanegeo::sim
