// Procedural road network: a town grid (4-way and T junctions, stop lines), a rural loop and a
// motorway section, as a map of lane markings plus the drivable lanes the simulator follows.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "lanegeo/io/map_data.hpp"
#include "lanegeo/sim/dash_pattern.hpp"
#include "lanegeo/sim/network_config.hpp"

namespace lanegeo::sim {

struct GeneratedNetwork {
  io::MapData map;                 // markings (dashed lines continuous) + lanes with successors
  DashPatternTable dash_patterns;  // physical dashes of every Dashed marking in `map`
  std::unordered_map<std::uint64_t, double> lane_speed_limits_mps;  // every lane of `map`
  std::vector<std::uint64_t> rural_lane_ids;     // lanes of the rural road, in its direction
  std::vector<std::uint64_t> motorway_lane_ids;  // lanes of the motorway (both carriageways)
  int four_way_junctions = 0;
  int t_junctions = 0;
  int stop_lines = 0;
};

/// Builds the whole network with its side tables. Deterministic per seed.
/// Throws std::invalid_argument for an invalid config (the message names the field).
GeneratedNetwork buildNetwork(const NetworkConfig& config, std::uint64_t seed);

/// The map only (markings and lanes); see buildNetwork for the dash patterns and speed limits.
io::MapData generateNetwork(const NetworkConfig& config, std::uint64_t seed);

}  // namespace lanegeo::sim
