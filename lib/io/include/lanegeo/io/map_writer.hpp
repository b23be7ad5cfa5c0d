// Writing MapData (markings and lanes) as OSM XML (Lanelet2 conventions) or GeoJSON, so a
// generated network loads back identically through loadMap().
//
// OSM: markings are ways `type=line_thin` with subtype; a lane is a relation
// `type=lanelet subtype=road` with members left/right (the marking way when the bound
// equals a marking's points in either direction, else a `type=virtual` way) and
// `centerline` (a virtual way); `one_way=no` when
// bidirectional; successors in the tag `lanegeo:successors` ("12;13").
// Projection local: nodes carry `local_x`/`local_y` tags (exact, 17 digits) and lat/lon from
// the origin; utm: lat/lon only.
// GeoJSON: markings are LineString features (id, properties type/subtype); a lane is a
// MultiLineString feature [left, right, centre] with properties {type: "lanelet", subtype,
// one_way, successors}; coordinates are [x, y] metres (local) or [lon, lat] (utm).
#pragma once

#include <string>

#include "lanegeo/io/map_data.hpp"
#include "lanegeo/io/map_loader.hpp"
#include "lanegeo/io/projection.hpp"

namespace lanegeo::io {

struct MapWriteOptions {
  Projection projection{Projection::Type::Local, {}};
  MapFormat format = MapFormat::Auto;  // Auto: by extension
};

/// Throws IoError when the file cannot be written or the data cannot be represented
/// (non-finite point, polyline with < 2 points, duplicate ids).
void writeMap(const std::string& path, const MapData& map, const MapWriteOptions& options);

}  // namespace lanegeo::io
