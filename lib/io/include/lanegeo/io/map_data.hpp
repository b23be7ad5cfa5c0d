// What a map file holds once loaded and projected: the lane markings the method matches
// against, and the drivable lanes the simulator drives along.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lanegeo/core/marking.hpp"

namespace lanegeo::io {

/// A drivable lane (a Lanelet2 lanelet of a road / highway / play_street, or a lane of a
/// generated network), world frame, metres.
struct Lane {
  std::uint64_t id = 0;
  core::Polyline2 left;    // left bound, in driving direction
  core::Polyline2 right;   // right bound, in driving direction
  core::Polyline2 centre;  // centre line, in driving direction
  std::vector<std::uint64_t> successors;  // lanes that continue this one
  bool bidirectional = false;             // may also be driven from end to start
};

/// A loaded map.
struct MapData {
  std::vector<core::MapMarking> markings;
  std::vector<Lane> lanes;
  std::vector<std::string> warnings;  // non-fatal findings, e.g. ways skipped and why
};

}  // namespace lanegeo::io
