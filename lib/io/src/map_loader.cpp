#include "lanegeo/io/map_loader.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "lanegeo/io/io_error.hpp"
#include "map_readers.hpp"

namespace lanegeo::io {

MapFormat mapFormatFromPath(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".osm" || ext == ".xml") return MapFormat::Osm;
  if (ext == ".geojson" || ext == ".json") return MapFormat::GeoJson;
  throw IoError(path, "", "unknown map format '" + ext +
                              "' (expected .osm/.xml or .geojson/.json, or say the format)");
}

MapData loadMap(const std::string& path, const MapLoadOptions& options) {
  if (options.projection.type == Projection::Type::Utm) {
    try {
      UtmProjector check(options.projection.origin);
    } catch (const IoError& e) {
      throw IoError(path, "projection.origin", e.reason());
    }
  }
  if (!(options.centre_spacing_m > 0.0) || !(options.successor_tolerance_m >= 0.0)) {
    throw IoError(path, "MapLoadOptions", "centre_spacing_m must be > 0 and successor_tolerance_m >= 0");
  }
  const MapFormat format = options.format == MapFormat::Auto ? mapFormatFromPath(path) : options.format;
  if (!std::filesystem::is_regular_file(path)) throw IoError(path, "", "no such file");
  return format == MapFormat::Osm ? detail::readOsmMap(path, options)
                                  : detail::readGeoJsonMap(path, options);
}

}  // namespace lanegeo::io
