#include "lanegeo/io/projection.hpp"

#include <GeographicLib/UTMUPS.hpp>
#include <cmath>
#include <exception>

#include "lanegeo/io/io_error.hpp"

namespace lanegeo::io {

Projection::Type parseProjectionType(const std::string& text, const std::string& file,
                                     const std::string& where) {
  if (text == "utm") return Projection::Type::Utm;
  if (text == "local") return Projection::Type::Local;
  throw IoError(file, where, "unknown projection '" + text + "' (expected utm or local)");
}

const char* projectionTypeName(Projection::Type type) {
  return type == Projection::Type::Utm ? "utm" : "local";
}

UtmProjector::UtmProjector(const GeoPoint& origin) {
  if (!std::isfinite(origin.lat_deg) || !std::isfinite(origin.lon_deg) ||
      std::abs(origin.lat_deg) > 84.0 || std::abs(origin.lon_deg) > 180.0) {
    throw IoError("projection", "origin",
                  "lat/lon out of the UTM range (|lat| <= 84, |lon| <= 180): " +
                      std::to_string(origin.lat_deg) + ", " + std::to_string(origin.lon_deg));
  }
  // The origin fixes the zone and hemisphere of the whole map (Lanelet2 UtmProjector).
  GeographicLib::UTMUPS::Forward(origin.lat_deg, origin.lon_deg, zone_, northp_,
                                 origin_easting_m_, origin_northing_m_);
}

Eigen::Vector2d UtmProjector::forward(const GeoPoint& p) const {
  if (!std::isfinite(p.lat_deg) || !std::isfinite(p.lon_deg) || std::abs(p.lat_deg) > 90.0) {
    throw IoError("projection", "", "invalid lat/lon");
  }
  int zone = 0;
  bool northp = true;
  double easting = 0.0, northing = 0.0, gamma = 0.0, k = 0.0;
  try {
    // Forced into the origin's zone (setzone = zone_), then into its hemisphere: the
    // world frame is one transverse-Mercator plane even across zone borders / the equator.
    GeographicLib::UTMUPS::Forward(p.lat_deg, p.lon_deg, zone, northp, easting, northing,
                                   gamma, k, zone_);
    if (northp != northp_) {
      GeographicLib::UTMUPS::Transfer(zone, northp, easting, northing, zone_, northp_, easting,
                                      northing, zone);
    }
  } catch (const std::exception& e) {
    throw IoError("projection", "", std::string("UTM projection failed: ") + e.what());
  }
  return {easting - origin_easting_m_, northing - origin_northing_m_};
}

GeoPoint UtmProjector::reverse(const Eigen::Vector2d& xy) const {
  GeoPoint p;
  GeographicLib::UTMUPS::Reverse(zone_, northp_, xy.x() + origin_easting_m_,
                                 xy.y() + origin_northing_m_, p.lat_deg, p.lon_deg);
  return p;
}

}  // namespace lanegeo::io
