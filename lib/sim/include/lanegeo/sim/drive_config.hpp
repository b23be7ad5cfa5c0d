// Settings of one simulated drive over a lane map (simulateDrive).
#pragma once

#include <cstdint>
#include <unordered_map>

#include "lanegeo/sim/dash_pattern.hpp"
#include "lanegeo/sim/noise_config.hpp"

namespace lanegeo::sim {

struct RouteConfig {
  double length_km = 7.0;          // the drive stops after this distance (or earlier, reported)
  std::uint64_t start_lane_id = 0;  // 0: a random lane
  bool prefer_unvisited = true;     // at a junction take the least driven successor (ties random)
  /// Prefer lanes along painted markings (>= 20 % of the centre within marked_lane_radius_m of
  /// a marking): the paper drove where its map was annotated; real maps are partly unmarked.
  bool prefer_marked_lanes = true;
  double marked_lane_radius_m = 6.0;
  /// Dead end (no successor): turn around onto the nearest lane starting within this radius;
  /// nothing there -> the drive stops early and says so in its warnings.
  double turnaround_search_radius_m = 40.0;
  double successor_join_tolerance_m = 0.5;     // lanes whose ends meet this close are connected
  double successor_max_heading_change_deg = 60.0;
  int max_lane_steps = 200000;  // bound on the route loop
  int max_start_attempts = 16;  // random start (start_lane_id 0): starts tried for the length
};

struct SpeedProfileConfig {
  double default_speed_limit_mps = 50.0 / 3.6;  // lanes without an entry in lane_speed_limits
  double max_lateral_accel_mps2 = 2.0;          // v <= sqrt(a_lat / curvature) in turns
  double max_accel_mps2 = 1.5;
  double max_decel_mps2 = 2.0;
  double min_speed_mps = 1.0;                 // floor of the curvature limit (tight turnarounds)
  double junction_stop_probability = 0.3;     // full stop before a junction (branching lanes)
  double junction_stop_min_s = 1.0;
  double junction_stop_max_s = 5.0;
  double junction_min_heading_spread_deg = 30.0;  // successors this different make a junction
  double path_step_m = 0.5;                   // resampling of the driven path
  double path_smoothing_half_window_m = 2.0;  // moving average of the path (kinks between lanes)
};

struct DriveConfig {
  RouteConfig route;
  SpeedProfileConfig speed;
  NoiseConfig noise;
  DashPatternTable dash_patterns;  // physical dashes of the map's Dashed markings
  std::unordered_map<std::uint64_t, double> lane_speed_limits_mps;
  double frame_rate_hz = 10.0;
  double start_stamp_s = 1700000000.0;
};

}  // namespace lanegeo::sim
