// From lanelet relations (bounds as read) to Lane: orientation fixes, centre line,
// successors (internal header, shared by the OSM and GeoJSON readers).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lanegeo/io/map_data.hpp"

namespace lanegeo::io::detail {

struct RawLanelet {
  std::uint64_t id = 0;
  core::Polyline2 left;                 // as stored in the file
  core::Polyline2 right;                // as stored in the file
  std::optional<core::Polyline2> centre;  // given centerline, if any
  bool bidirectional = false;
  std::optional<std::vector<std::uint64_t>> successors;  // given explicitly, if any
};

struct LaneBuildSettings {
  double centre_spacing_m = 1.0;
  double successor_tolerance_m = 0.05;
  std::size_t max_centre_points = 10000000;  // computed centre-line points of all lanes
  double max_lanelet_length_m = 20000.0;     // a lanelet with a longer bound is skipped
};

/// Orientation rule: the right bound is reversed when it runs against the left one (its
/// ends are closer to the left's opposite ends); then both are reversed when the left bound
/// lies to the right of the driving direction, so that "left" is on the left. A given centre
/// line is oriented like the bounds. A computed centre line is the mean of both bounds
/// resampled at equal arc-length fractions (spacing <= centre_spacing_m). Successors (when not
/// given) are the lanes whose bound start points meet this lane's bound end points (left to
/// left, right to right) within the tolerance, or, for a two-way lane, its end points reversed.
/// A lanelet with a bound longer than settings.max_lanelet_length_m (or not finite) is
/// skipped with a warning ("<file>: lanelet <id>: ...") appended to `warnings`. Throws IoError
/// naming `file` and the lanelet whose computed centre line would take the map's computed
/// centre-line points above settings.max_centre_points, before it is made (far-away bound
/// nodes: a few bytes of input, lines of millions of points).
std::vector<Lane> buildLanes(std::vector<RawLanelet> lanelets, const LaneBuildSettings& settings,
                             const std::string& file, std::vector<std::string>& warnings);

/// Polyline resampled at n >= 2 points of equal arc-length fractions (first and last kept).
core::Polyline2 resampleByFraction(const core::Polyline2& line, std::size_t n);

double polylineLength(const core::Polyline2& line);

}  // namespace lanegeo::io::detail
