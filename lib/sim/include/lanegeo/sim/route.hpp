// The route of a drive over a lane map: lanes chained through their successors, random
// (seeded) choices at junctions, dead ends left by turning onto a nearby lane.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lanegeo/io/map_data.hpp"
#include "lanegeo/sim/drive_config.hpp"

namespace lanegeo::sim {

struct PlannedRoute {
  core::Polyline2 path;                    // driven line (lane centres + turnarounds), world, m
  std::vector<std::uint64_t> segment_lane_ids;  // lane of segment [k, k+1]; 0 on a turnaround
  std::vector<double> junction_s_m;        // arc lengths where a lane ends at a real junction
  std::vector<std::uint64_t> lane_ids;     // lanes in driving order
  double length_m = 0.0;
  double marked_length_m = 0.0;  // of it along painted markings (lane length x marked share)
  bool stopped_early = false;
  int turnarounds = 0;
  std::vector<std::string> warnings;
};

/// Plans a route of config.length_km (cut to exactly that length when reached).
/// A "real junction" is a lane end whose successors' end headings spread over more than
/// junction_min_heading_spread_deg. Throws std::invalid_argument when the map has no usable
/// lane or config.start_lane_id is not one of them.
PlannedRoute planRoute(const io::MapData& map, const RouteConfig& config,
                       double junction_min_heading_spread_deg, std::uint64_t seed);

}  // namespace lanegeo::sim
