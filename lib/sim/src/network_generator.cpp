#include "lanegeo/sim/network_generator.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "network_builder.hpp"
#include "network_layouts.hpp"

namespace lanegeo::sim {
namespace {

void require(bool ok, const std::string& field, const std::string& rule, double value) {
  if (!ok) {
    throw std::invalid_argument("NetworkConfig." + field + ": must be " + rule + ", got " +
                                std::to_string(value));
  }
}

void validateProfile(const RoadProfileConfig& p, const std::string& where) {
  require(p.lanes_per_direction >= 1 && p.lanes_per_direction <= 8, where + ".lanes_per_direction",
          "in [1, 8]", p.lanes_per_direction);
  require(p.lane_width_m >= 2.0 && p.lane_width_m <= 6.0, where + ".lane_width_m", "in [2, 6]", p.lane_width_m);
  require(p.median_width_m >= 0.0 && p.median_width_m <= 50.0, where + ".median_width_m", "in [0, 50]",
          p.median_width_m);
  require(p.dashes.dash_length_m > 0.0 && p.dashes.gap_length_m > 0.0, where + ".dashes",
          "positive dash and gap lengths", p.dashes.dash_length_m);
  require(p.speed_limit_mps > 0.0 && p.speed_limit_mps < 70.0, where + ".speed_limit_mps", "in (0, 70)",
          p.speed_limit_mps);
}

void validate(const NetworkConfig& c) {
  require(c.point_step_m >= 0.2 && c.point_step_m <= 20.0, "point_step_m", "in [0.2, 20]", c.point_step_m);
  require(c.junction_min_radius_m >= 0.0, "junction_min_radius_m", ">= 0", c.junction_min_radius_m);
  if (c.town.enabled) {
    require(c.town.nodes_x >= 2 && c.town.nodes_x <= 100, "town.nodes_x", "in [2, 100]", c.town.nodes_x);
    require(c.town.nodes_y >= 2 && c.town.nodes_y <= 100, "town.nodes_y", "in [2, 100]", c.town.nodes_y);
    validateProfile(c.town.road, "town.road");
    const double min_block = 2.0 * (c.town.road.lanes_per_direction * c.town.road.lane_width_m +
                                    c.town.road.median_width_m / 2.0 + c.town.corner_radius_m) + 10.0;
    require(c.town.block_x_m >= min_block, "town.block_x_m", ">= " + std::to_string(min_block), c.town.block_x_m);
    require(c.town.block_y_m >= min_block, "town.block_y_m", ">= " + std::to_string(min_block), c.town.block_y_m);
    require(c.town.removed_street_fraction >= 0.0 && c.town.removed_street_fraction <= 1.0,
            "town.removed_street_fraction", "in [0, 1]", c.town.removed_street_fraction);
    require(c.town.corner_radius_m >= 0.0 && c.town.corner_radius_m <= 50.0, "town.corner_radius_m",
            "in [0, 50]", c.town.corner_radius_m);
  }
  if (c.rural.enabled) {
    validateProfile(c.rural.road, "rural.road");
    require(c.rural.min_straight_m >= 50.0 && c.rural.max_straight_m >= c.rural.min_straight_m,
            "rural.min_straight_m", ">= 50 and <= max_straight_m", c.rural.min_straight_m);
    require(c.rural.min_curve_radius_m >= 20.0 && c.rural.max_curve_radius_m >= c.rural.min_curve_radius_m,
            "rural.min_curve_radius_m", ">= 20 and <= max_curve_radius_m", c.rural.min_curve_radius_m);
    require(c.rural.standalone_length_m >= 100.0 && c.rural.standalone_length_m <= 1e6,
            "rural.standalone_length_m", "in [100, 1e6]", c.rural.standalone_length_m);
  }
  if (c.motorway.enabled) {
    validateProfile(c.motorway.road, "motorway.road");
    require(c.motorway.length_m >= 200.0 && c.motorway.length_m <= 1e6, "motorway.length_m",
            "in [200, 1e6]", c.motorway.length_m);
    require(c.motorway.min_curve_radius_m >= 100.0 &&
                c.motorway.max_curve_radius_m >= c.motorway.min_curve_radius_m,
            "motorway.min_curve_radius_m", ">= 100 and <= max_curve_radius_m", c.motorway.min_curve_radius_m);
  }
  if (!c.town.enabled && !c.rural.enabled && !c.motorway.enabled) {
    throw std::invalid_argument("NetworkConfig: town, rural and motorway are all disabled: nothing to build");
  }
}

}  // namespace

GeneratedNetwork buildNetwork(const NetworkConfig& config, std::uint64_t seed) {
  validate(config);
  Rng rng = makeRng(seed, RngStream::Network);
  NetworkBuilder builder(config.point_step_m, config.junction_min_radius_m, config.town.corner_radius_m);
  if (config.town.enabled) {
    const TownLayout town = addTownGrid(config.town, config.point_step_m, rng, builder);
    if (config.rural.enabled) addRuralLoop(config.rural, config.town, town, config.point_step_m, rng, builder);
  } else if (config.rural.enabled) {
    addStandaloneRural(config.rural, config.point_step_m, rng, builder);
  }
  if (config.motorway.enabled) addMotorway(config.motorway, config.point_step_m, rng, builder);
  GeneratedNetwork out;
  out.dash_patterns.fallback = config.town.road.dashes;
  builder.build(out);
  return out;
}

io::MapData generateNetwork(const NetworkConfig& config, std::uint64_t seed) {
  return buildNetwork(config, seed).map;
}

}  // namespace lanegeo::sim
