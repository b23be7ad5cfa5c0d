// Turns a road graph (nodes, roads with a centre alignment and a cross-section) into markings
// and lanes: roads are trimmed at their junctions, junctions get lane connectors (straight,
// left, right), kerb-corner edge lines and stop lines (internal).
#pragma once

#include <cstdint>
#include <vector>

#include "lanegeo/sim/network_config.hpp"
#include "lanegeo/sim/network_generator.hpp"
#include "polyline_ops.hpp"

namespace lanegeo::sim {

enum class RoadKind { Town, Rural, Motorway };

class NetworkBuilder {
 public:
  NetworkBuilder(double point_step_m, double junction_min_radius_m, double corner_radius_m);

  int addNode(const geom::Vec2& position);
  /// `centre` runs from node `from` to node `to` (its end points are the node positions).
  void addRoad(int from, int to, core::Polyline2 centre, const RoadProfileConfig& profile,
               RoadKind kind);
  int nodeCount() const { return static_cast<int>(nodes_.size()); }

  /// Emits everything into `out` (appends; ids continue from what `out` already holds).
  void build(GeneratedNetwork& out) const;

 private:
  struct Road {
    int from, to;
    core::Polyline2 centre;
    RoadProfileConfig profile;
    RoadKind kind;
  };
  struct Arm {        // one road end at a node
    std::size_t road;
    bool at_start;    // the road's `from` end
    double angle;     // outward direction from the node
  };
  struct ArmLanes {   // lanes of one arm, each ordered left -> right in its driving direction
    std::vector<std::uint64_t> incoming, outgoing;
    geom::Vec2 point{0.0, 0.0}, outward{1.0, 0.0};  // trimmed centre end, direction away from node
    const RoadProfileConfig* profile = nullptr;
  };

  double halfWidth(const RoadProfileConfig& p) const;
  void buildJunction(int node, const std::vector<Arm>& arms, const std::vector<ArmLanes>& lanes,
                     GeneratedNetwork& out, std::uint64_t& next_lane_id,
                     std::uint64_t& next_marking_id) const;

  double point_step_m_;
  double junction_min_radius_m_;
  double corner_radius_m_;
  std::vector<geom::Vec2> nodes_;
  std::vector<Road> roads_;
};

}  // namespace lanegeo::sim
