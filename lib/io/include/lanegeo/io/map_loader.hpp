// Loading a lane-marking map file (OSM XML in Lanelet2/JOSM conventions, or GeoJSON) into
// world-frame MapData. A malformed or truncated file throws IoError; a map is never
// returned half-read. Non-fatal skips are listed in MapData::warnings.
//
// Markings (file order): OSM ways with type line_thin/line_thick (subtype rule in
// marking_tags.hpp), plus ways with no tag at all when untagged_ways_as_unknown; GeoJSON
// LineString/MultiLineString features whose properties.type is absent or line_thin/thick.
// A marking with < 2 points is skipped with a warning. OSM is read streaming (top-level
// elements one at a time); GeoJSON is parsed as one JSON document.
// Lanes (file order): lanelets (OSM relations / GeoJSON features with type "lanelet") of
// subtype road, highway or play_street. Left/right are oriented in the driving direction
// (see lane_builder rules: a bound running against the other is reversed; the left bound
// ends up on the left); the centre is the `centerline` member if present, else the mean of
// both bounds resampled at <= centre_spacing_m. bidirectional = `one_way` "no"/"false".
// successors = the `lanegeo:successors` tag if present, else every lane whose start (its
// bounds' first points, left to left and right to right) lies within successor_tolerance_m
// of this lane's end, and every two-way lane whose END meets this lane's end with sides
// swapped (it is then entered driving it backwards). Only this forward direction is
// listed: the lanes that continue a two-way lane driven backwards are not. A lanelet with a
// bound longer than max_lanelet_length_m is skipped with a warning; computed centre lines
// beyond max_centre_points in all make the read fail (IoError naming the lanelet).
#pragma once

#include <cstddef>

#include <string>

#include "lanegeo/core/marking.hpp"
#include "lanegeo/io/map_data.hpp"
#include "lanegeo/io/projection.hpp"

namespace lanegeo::io {

enum class MapFormat { Auto, Osm, GeoJson };  // Auto: by extension (.osm/.xml, .geojson/.json)

struct MapLoadOptions {
  Projection projection;            // utm with origin, or local
  MapFormat format = MapFormat::Auto;
  bool untagged_ways_as_unknown = false;  // OSM ways without any tag -> Unknown markings
  core::MarkingType mixed_double_line_type = core::MarkingType::Solid;  // solid_dashed etc.
  bool load_lanes = true;                 // fill MapData::lanes from lanelet relations
  double centre_spacing_m = 1.0;          // centre line sample spacing when computed
  double successor_tolerance_m = 0.05;    // bound end points closer than this connect
  std::size_t max_centre_points = 10000000;  // computed centre-line points of all lanes; more:
                                             // IoError naming the lanelet (160 MB at the limit)
  double max_lanelet_length_m = 20000.0;  // a lanelet with a longer bound: skipped, a warning
};

/// Throws IoError naming the file, the element (way/node/relation id, feature index) or
/// the XML line, and the reason.
MapData loadMap(const std::string& path, const MapLoadOptions& options);

/// Format that `path` has under MapFormat::Auto; throws IoError for an unknown extension.
MapFormat mapFormatFromPath(const std::string& path);

}  // namespace lanegeo::io
