// How a dashed marking is painted. The network's map (as Lanelet2 draws it) holds a dashed
// line as ONE continuous polyline of type Dashed; the detector sees the physical dashes, and
// DetectionSimulator::mapWithPaintedDashes() turns the map into one marking per dash (as a
// map annotated on aerial imagery has it). This side table says, per map marking id, how
// long the dashes and gaps are.
#pragma once

#include <cstdint>
#include <unordered_map>

namespace lanegeo::sim {

struct DashPattern {
  double dash_length_m = 3.0;  // painted part
  double gap_length_m = 6.0;   // unpainted part
  double period_m() const { return dash_length_m + gap_length_m; }
};

/// German guidance (RMS): urban lane lines 3 m / 6 m, rural roads and motorways 6 m / 12 m.
inline constexpr DashPattern kUrbanDashes{3.0, 6.0};
inline constexpr DashPattern kRuralDashes{6.0, 12.0};
inline constexpr DashPattern kMotorwayDashes{6.0, 12.0};

struct DashPatternTable {
  DashPattern fallback = kUrbanDashes;  // markings not listed (e.g. loaded Lanelet2 maps)
  std::unordered_map<std::uint64_t, DashPattern> by_marking_id;

  const DashPattern& forMarking(std::uint64_t id) const {
    const auto it = by_marking_id.find(id);
    return it == by_marking_id.end() ? fallback : it->second;
  }
};

}  // namespace lanegeo::sim
