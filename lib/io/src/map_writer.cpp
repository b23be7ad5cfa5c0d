#include "lanegeo/io/map_writer.hpp"

#include "lanegeo/io/io_error.hpp"
#include "map_writers.hpp"

namespace lanegeo::io {

void writeMap(const std::string& path, const MapData& map, const MapWriteOptions& options) {
  try {
    UtmProjector check(options.projection.origin);
  } catch (const IoError& e) {
    throw IoError(path, "projection.origin", e.reason());
  }
  const MapFormat format = options.format == MapFormat::Auto ? mapFormatFromPath(path) : options.format;
  if (format == MapFormat::Osm) {
    detail::writeOsmMap(path, map, options.projection);
  } else {
    detail::writeGeoJsonMap(path, map, options.projection);
  }
}

}  // namespace lanegeo::io
