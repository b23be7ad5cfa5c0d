// The two map parsers behind loadMap() (internal header).
#pragma once

#include <string>

#include "lanegeo/io/map_loader.hpp"

namespace lanegeo::io::detail {

MapData readOsmMap(const std::string& path, const MapLoadOptions& options);
MapData readGeoJsonMap(const std::string& path, const MapLoadOptions& options);

}  // namespace lanegeo::io::detail
