// The map the service serves, swapped atomically by load_map: frames in flight finish on
// the map they started with (they hold a shared_ptr), the next frame uses the new one.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <string>

#include "lanegeo/core/lane_map.hpp"
#include "lanegeo/service/service_config.hpp"

namespace lanegeo::service {

struct LoadedMap {
  std::shared_ptr<const core::LaneMap> map;
  std::string path;          // canonical path of the file
  std::size_t markings = 0;  // lane markings loaded
  double length_m = 0.0;     // their total length (m)
};

class MapStore {
 public:
  std::shared_ptr<const LoadedMap> current() const { return std::atomic_load(&current_); }
  void set(std::shared_ptr<const LoadedMap> map) { std::atomic_store(&current_, std::move(map)); }

 private:
  std::shared_ptr<const LoadedMap> current_;
};

/// Result codes of lanegeo_msgs/srv/LoadMap (as nav2_msgs/srv/LoadMap).
enum class MapLoadResult : std::uint8_t {
  Success = 0,
  MapDoesNotExist = 1,
  InvalidMapData = 2,
  PermissionDenied = 3,
  UndefinedFailure = 255,
};

const char* toString(MapLoadResult result);

struct MapLoadOutcome {
  MapLoadResult result = MapLoadResult::UndefinedFailure;
  std::string message;
  std::shared_ptr<const LoadedMap> map;  // set on Success
};

struct MapRequest {
  std::string url;     // a path or a file:// URL
  std::string format;  // "" = by extension, "osm", "geojson"
  double origin_lat = std::numeric_limits<double>::quiet_NaN();  // NaN = configured origin
  double origin_lon = std::numeric_limits<double>::quiet_NaN();
};

/// Resolves `url` to a canonical path (symlinks and `..` resolved) that must lie inside
/// one of maps.allowed_dirs and be at most maps.max_file_mb large. On failure the outcome
/// carries the code and why; on success `message` holds the canonical path.
MapLoadOutcome resolveMapPath(const std::string& url, const MapsConfig& maps);

/// resolveMapPath + load + build the LaneMap. Never throws.
MapLoadOutcome loadMap(const MapRequest& request, const MapsConfig& maps,
                       const core::LaneMapConfig& lane_map_config);

}  // namespace lanegeo::service
