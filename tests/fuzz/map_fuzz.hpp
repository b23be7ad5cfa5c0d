// The map readers' fuzz step, shared by fuzz_osm_map and fuzz_geojson_map (tests/fuzz/):
// the file is read with the UTM projection (lat/lon, as the shared Lanelet2 maps) and with
// the local one (x/y metres; OSM local_x / local_y tags, untagged OSM ways as markings),
// lanes included, so both coordinate paths and the lanelet builder see every input.
#pragma once

#include <cstdlib>
#include <string>

#include "lanegeo/io/io_error.hpp"
#include "lanegeo/io/map_loader.hpp"

namespace lanegeo::fuzz {

inline void fuzzMapFile(const std::string& path, io::MapFormat format) {
  for (int variant = 0; variant < 2; ++variant) {
    io::MapLoadOptions options;
    options.format = format;
    if (variant == 0) {
      options.projection.type = io::Projection::Type::Utm;
      options.projection.origin = {49.0, 8.4};
    } else {
      options.projection.type = io::Projection::Type::Local;
      options.untagged_ways_as_unknown = true;
    }
    try {
      const io::MapData map = io::loadMap(path, options);
      for (const auto& m : map.markings) {
        if (m.points.size() < 2) std::abort();  // documented: markings have >= 2 points
      }
    } catch (const io::IoError&) {
      // the reader's error: expected for bad input
    }
  }
}

}  // namespace lanegeo::fuzz
