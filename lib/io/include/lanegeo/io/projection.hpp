// How lat/lon in a map file become world-frame metres (dataset-format.md, "dataset.yaml").
#pragma once

#include <Eigen/Core>
#include <string>

namespace lanegeo::io {

struct GeoPoint {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
};

struct Projection {
  enum class Type { Utm, Local };
  /// Utm: world = UTM(zone of origin) - UTM(origin), like Lanelet2's UtmProjector.
  /// Local: the map's coordinates already are world metres (OSM local_x/local_y tags,
  /// GeoJSON x/y); the origin is then only used to write lat/lon for completeness.
  Type type = Type::Utm;
  GeoPoint origin;
};

/// "utm" / "local" -> type; throws IoError(file, where, "unknown projection 'x' ...").
Projection::Type parseProjectionType(const std::string& text, const std::string& file,
                                     const std::string& where);
const char* projectionTypeName(Projection::Type type);

/// Forward and inverse UTM mapping with a fixed origin (GeographicLib UTMUPS). Points are
/// projected into the origin's zone and hemisphere even when they lie outside it, so a map
/// crossing a zone border stays one continuous plane (as Lanelet2 does).
class UtmProjector {
 public:
  /// Throws IoError when the origin is not a valid lat/lon (|lat| > 84 etc.).
  explicit UtmProjector(const GeoPoint& origin);
  /// lat/lon (degrees) -> world metres. Throws IoError(where = "") on invalid input.
  Eigen::Vector2d forward(const GeoPoint& p) const;
  /// world metres -> lat/lon (degrees).
  GeoPoint reverse(const Eigen::Vector2d& xy) const;
  int zone() const { return zone_; }
  bool northp() const { return northp_; }

 private:
  int zone_ = 0;
  bool northp_ = true;
  double origin_easting_m_ = 0.0;
  double origin_northing_m_ = 0.0;
};

}  // namespace lanegeo::io
