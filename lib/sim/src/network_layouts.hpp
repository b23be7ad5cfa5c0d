// The pieces of the generated network as road graphs (internal): town grid, rural roads,
// motorway section.
#pragma once

#include <vector>

#include "lanegeo/sim/network_config.hpp"
#include "lanegeo/sim/rng.hpp"
#include "network_builder.hpp"

namespace lanegeo::sim {

struct TownLayout {
  std::vector<std::vector<int>> node_ids;  // [ix][iy]
};

/// Grid of nodes_x * nodes_y junctions with streets between neighbours; some interior streets
/// removed (-> T junctions). Corners are bends, border nodes T junctions.
TownLayout addTownGrid(const TownGridConfig& config, double point_step_m, Rng& rng,
                       NetworkBuilder& builder);

/// Rural loop from the town's east border (node row ~1/3) out and back (node row ~2/3):
/// km-long straights, curves of radius [min, max]_curve_radius_m.
void addRuralLoop(const RuralRoadConfig& config, const TownGridConfig& town,
                  const TownLayout& layout, double point_step_m, Rng& rng, NetworkBuilder& builder);

/// One open rural road of standalone_length_m starting at the origin heading east.
void addStandaloneRural(const RuralRoadConfig& config, double point_step_m, Rng& rng,
                        NetworkBuilder& builder);

/// Dual-carriageway motorway section, open at both ends.
void addMotorway(const MotorwayConfig& config, double point_step_m, Rng& rng,
                 NetworkBuilder& builder);

}  // namespace lanegeo::sim
