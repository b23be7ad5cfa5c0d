// Loading a lane-marking map file (OSM XML in Lanelet2/JOSM conventions, or GeoJSON) into
// world-frame MapData. A malformed or truncated file throws IoError; a map is never
// returned half-read. Non-fatal skips are listed in MapData::warnings.
#pragma once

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
};

/// Throws IoError naming the file, the element (way/node/relation id, feature index) or
/// the XML line, and the reason.
MapData loadMap(const std::string& path, const MapLoadOptions& options);

/// Format that `path` has under MapFormat::Auto; throws IoError for an unknown extension.
MapFormat mapFormatFromPath(const std::string& path);

}  // namespace lanegeo::io
