#include "lanegeo/service/map_store.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>

#include "lanegeo/io/io_error.hpp"
#include "lanegeo/io/map_loader.hpp"

namespace lanegeo::service {

namespace {

namespace fs = std::filesystem;

MapLoadOutcome fail(MapLoadResult r, std::string message) { return {r, std::move(message), nullptr}; }

bool inside(const fs::path& path, const fs::path& dir) {
  auto p = path.begin();
  for (auto d = dir.begin(); d != dir.end(); ++d, ++p) {
    if (d->empty()) continue;  // trailing separator
    if (p == path.end() || *p != *d) return false;
  }
  return true;
}

double polylineLength(const core::Polyline2& points) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

}  // namespace

const char* toString(MapLoadResult result) {
  switch (result) {
    case MapLoadResult::Success: return "SUCCESS";
    case MapLoadResult::MapDoesNotExist: return "MAP_DOES_NOT_EXIST";
    case MapLoadResult::InvalidMapData: return "INVALID_MAP_DATA";
    case MapLoadResult::PermissionDenied: return "PERMISSION_DENIED";
    case MapLoadResult::UndefinedFailure: return "UNDEFINED_FAILURE";
  }
  return "UNDEFINED_FAILURE";
}

MapLoadOutcome resolveMapPath(const std::string& url, const MapsConfig& maps) {
  std::string path = url;
  if (const auto scheme = url.find("://"); scheme != std::string::npos) {
    if (url.compare(0, scheme, "file") != 0) {
      return fail(MapLoadResult::UndefinedFailure,
                  "unsupported URL scheme in '" + url + "' (only paths and file:// URLs)");
    }
    path = url.substr(scheme + 3);
  }
  if (path.empty()) return fail(MapLoadResult::MapDoesNotExist, "empty map_url");
  if (path.find('\0') != std::string::npos) {
    return fail(MapLoadResult::PermissionDenied, "map_url contains a NUL character");
  }
  if (maps.allowed_dirs.empty()) {
    return fail(MapLoadResult::PermissionDenied, "no maps.allowed_dirs configured: loading is disabled");
  }
  std::error_code ec;
  const fs::path absolute = fs::absolute(fs::path(path), ec).lexically_normal();
  const bool exists = fs::exists(absolute, ec);
  // Canonical: symlinks and `..` resolved, so neither can escape an allowed directory.
  const fs::path real = exists ? fs::canonical(absolute, ec) : absolute;
  bool allowed = false;
  for (const auto& dir : maps.allowed_dirs) {
    std::error_code dir_ec;
    const fs::path real_dir = fs::weakly_canonical(fs::path(dir), dir_ec);
    if (!dir_ec && inside(real, real_dir)) allowed = true;
  }
  if (!allowed) {
    return fail(MapLoadResult::PermissionDenied,
                "'" + url + "' resolves to " + real.string() + ", outside maps.allowed_dirs");
  }
  if (!exists) return fail(MapLoadResult::MapDoesNotExist, "no such file: " + real.string());
  if (!fs::is_regular_file(real, ec)) {
    return fail(MapLoadResult::MapDoesNotExist, real.string() + " is not a regular file");
  }
  const auto size = fs::file_size(real, ec);
  if (ec) return fail(MapLoadResult::UndefinedFailure, real.string() + ": " + ec.message());
  if (static_cast<double>(size) > maps.max_file_mb * 1e6) {
    return fail(MapLoadResult::PermissionDenied,
                real.string() + " is " + std::to_string(size / 1000000) +
                    " MB, above maps.max_file_mb = " + std::to_string(maps.max_file_mb));
  }
  if (!std::ifstream(real).good()) {
    return fail(MapLoadResult::PermissionDenied, real.string() + ": not readable by the service");
  }
  return {MapLoadResult::Success, real.string(), nullptr};
}

MapLoadOutcome loadMap(const MapRequest& request, const MapsConfig& maps,
                       const core::LaneMapConfig& lane_map_config) {
  MapLoadOutcome resolved = resolveMapPath(request.url, maps);
  if (resolved.result != MapLoadResult::Success) return resolved;
  const std::string path = resolved.message;
  io::MapLoadOptions options;
  options.projection = maps.projection;
  options.untagged_ways_as_unknown = maps.untagged_ways_as_unknown;
  options.load_lanes = false;  // the service needs the markings only
  if (std::isnan(request.origin_lat) != std::isnan(request.origin_lon)) {
    return fail(MapLoadResult::UndefinedFailure,
                "origin_lat and origin_lon must both be set or both be NaN");
  }
  if (!std::isnan(request.origin_lat)) options.projection.origin = {request.origin_lat, request.origin_lon};
  if (request.format == "osm") {
    options.format = io::MapFormat::Osm;
  } else if (request.format == "geojson") {
    options.format = io::MapFormat::GeoJson;
  } else if (!request.format.empty()) {
    return fail(MapLoadResult::InvalidMapData,
                "unknown format '" + request.format + "' (expected \"\", osm or geojson)");
  }
  try {
    const io::MapData data = io::loadMap(path, options);
    if (data.markings.empty()) return fail(MapLoadResult::InvalidMapData, path + ": no lane markings");
    // Refused before the DA-LMR points and their index are built (issue 12).
    const std::size_t points = core::LaneMap::countPoints(data.markings, lane_map_config);
    if (points > maps.max_points) {
      return fail(MapLoadResult::InvalidMapData,
                  path + ": " + std::to_string(data.markings.size()) + " markings would make " +
                      std::to_string(points) + " DA-LMR points, above maps.max_points = " +
                      std::to_string(maps.max_points));
    }
    auto loaded = std::make_shared<LoadedMap>();
    loaded->map = core::LaneMap::build(data.markings, lane_map_config);
    loaded->path = path;
    loaded->markings = data.markings.size();
    for (const auto& m : data.markings) loaded->length_m += polylineLength(m.points);
    char summary[96];
    std::snprintf(summary, sizeof summary, ": %zu markings, %.1f m", loaded->markings, loaded->length_m);
    return {MapLoadResult::Success, "loaded " + path + summary, loaded};
  } catch (const io::IoError& e) {
    return fail(MapLoadResult::InvalidMapData, e.what());
  } catch (const std::exception& e) {
    return fail(MapLoadResult::UndefinedFailure, path + ": " + e.what());
  }
}

}  // namespace lanegeo::service
