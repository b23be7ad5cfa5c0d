// The two map writers behind writeMap() (internal header).
#pragma once

#include <string>

#include "lanegeo/io/map_data.hpp"
#include "lanegeo/io/projection.hpp"

namespace lanegeo::io::detail {

void writeOsmMap(const std::string& path, const MapData& map, const Projection& projection);
void writeGeoJsonMap(const std::string& path, const MapData& map, const Projection& projection);

}  // namespace lanegeo::io::detail
