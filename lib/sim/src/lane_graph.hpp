// Which lane may follow which (internal): every lane driven forwards, bidirectional lanes also
// backwards ("traversals"); successors are the map's declared ones plus every traversal that
// starts where this one ends, heading on (maps differ in how completely they list successors).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lanegeo/io/map_data.hpp"
#include "polyline_ops.hpp"

namespace lanegeo::sim {

struct Traversal {
  std::uint64_t lane_id = 0;
  bool reversed = false;
  core::Polyline2 centre;  // in driving direction
  double length_m = 0.0;
  geom::Vec2 start_heading{1.0, 0.0}, end_heading{1.0, 0.0};  // unit vectors
  std::vector<std::size_t> successors;  // traversal indices
  double marked_fraction = 0.0;  // share of the centre (every 5 m) with a map marking nearby
};

struct LaneGraph {
  std::vector<Traversal> traversals;
  std::vector<std::string> warnings;  // lanes skipped and why
  /// Traversals that start within `radius_m` of `p` (bounded scan of a spatial hash).
  std::vector<std::size_t> startsNear(const geom::Vec2& p, double radius_m) const;

  double cell_m = 10.0;
  std::vector<std::pair<std::int64_t, std::size_t>> start_cells;  // (cell key, traversal), sorted
};

/// marked_radius_m: a centre sample counts as marked when a marking point (every 2 m) lies
/// within this distance.
LaneGraph buildLaneGraph(const io::MapData& map, double join_tolerance_m, double max_heading_change_deg,
                         double marked_radius_m);

}  // namespace lanegeo::sim
