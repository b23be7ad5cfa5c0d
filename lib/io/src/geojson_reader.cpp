// GeoJSON (RFC 7946) FeatureCollection -> MapData. LineString / MultiLineString features
// are markings unless properties.type says otherwise (type optional: a feature without it is
// a marking typed by properties.subtype); features with properties.type "lanelet" are lanes
// (MultiLineString [left, right] or [left, right, centre]).
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>

#include "lane_builder.hpp"
#include "lanegeo/io/io_error.hpp"
#include "lanegeo/io/marking_tags.hpp"
#include "map_readers.hpp"

namespace lanegeo::io::detail {
namespace {

using nlohmann::json;

class GeoJsonReader {
 public:
  GeoJsonReader(const std::string& path, const MapLoadOptions& options)
      : path_(path), options_(options) {
    if (options.projection.type == Projection::Type::Utm) {
      projector_.emplace(options.projection.origin);
    }
  }

  MapData read() {
    std::ifstream in(path_, std::ios::binary);
    if (!in) throw IoError(path_, "", "cannot open the file");
    json doc;
    try {
      doc = json::parse(in);
    } catch (const json::exception& e) {  // parse_error, or out_of_range for 1e999
      throw IoError(path_, "JSON", std::string(e.what()) + " (malformed or truncated file)");
    }
    if (!doc.is_object() || doc.value("type", json()) != "FeatureCollection" ||
        !doc.contains("features") || !doc["features"].is_array()) {
      throw IoError(path_, "", "expected a FeatureCollection with a features array");
    }
    std::vector<RawLanelet> lanelets;
    const json& features = doc["features"];
    for (std::size_t i = 0; i < features.size(); ++i) readFeature(features[i], i, lanelets);
    assignMissingIds();
    if (options_.load_lanes) {
      map_.lanes = buildLanes(std::move(lanelets),
                              {options_.centre_spacing_m, options_.successor_tolerance_m,
                               options_.max_centre_points, options_.max_lanelet_length_m},
                              path_, map_.warnings);
    }
    return std::move(map_);
  }

 private:
  [[noreturn]] void fail(const std::string& where, const std::string& reason) const {
    throw IoError(path_, where, reason);
  }

  std::string stringProperty(const json& properties, const char* key, const std::string& where) {
    if (!properties.is_object() || !properties.contains(key)) return {};
    const json& value = properties[key];
    if (!value.is_string()) fail(where + ".properties." + key, "expected a string");
    return value.get<std::string>();
  }

  Eigen::Vector2d position(const json& p, const std::string& where) const {
    const char* expected = projector_ ? "expected [lon, lat] numbers" : "expected [x, y] numbers";
    if (!p.is_array() || p.size() < 2 || p.size() > 3 || !p[0].is_number() || !p[1].is_number()) {
      fail(where, expected);
    }
    const double a = p[0].get<double>(), b = p[1].get<double>();
    if (!std::isfinite(a) || !std::isfinite(b)) fail(where, expected);
    if (!projector_) return {a, b};
    if (std::abs(b) > 90.0 || std::abs(a) > 180.0) fail(where, "lat/lon out of range");
    return projector_->forward({b, a});
  }

  core::Polyline2 lineString(const json& coordinates, const std::string& where) const {
    if (!coordinates.is_array()) fail(where, "expected an array of positions");
    core::Polyline2 line;
    line.reserve(coordinates.size());
    for (std::size_t k = 0; k < coordinates.size(); ++k) {
      line.push_back(position(coordinates[k], where + "[" + std::to_string(k) + "]"));
    }
    return line;
  }

  std::vector<core::Polyline2> lines(const json& geometry, const std::string& where) {
    if (!geometry.is_object()) return {};
    // A typed default (value("type", std::string())) would throw nlohmann's type_error on a
    // non-string "type" (fuzz_geojson_map): that is the reader's own error instead.
    std::string type;
    if (geometry.contains("type")) {
      const json& type_value = geometry["type"];
      if (!type_value.is_string()) fail(where + ".type", "expected a string");
      type = type_value.get<std::string>();
    }
    if (!geometry.contains("coordinates")) fail(where, "geometry without coordinates");
    const json& coordinates = geometry["coordinates"];
    const std::string at = where + ".coordinates";
    if (type == "LineString") return {lineString(coordinates, at)};
    if (type != "MultiLineString") return {};
    if (!coordinates.is_array()) fail(at, "expected an array of line strings");
    std::vector<core::Polyline2> result;
    for (std::size_t k = 0; k < coordinates.size(); ++k) {
      result.push_back(lineString(coordinates[k], at + "[" + std::to_string(k) + "]"));
    }
    return result;
  }

  std::optional<std::uint64_t> featureId(const json& feature, const std::string& where) {
    if (!feature.contains("id")) return std::nullopt;
    const json& id = feature["id"];
    if (id.is_number_unsigned()) return id.get<std::uint64_t>();
    if (id.is_number_integer()) return static_cast<std::uint64_t>(id.get<std::int64_t>());
    fail(where + ".id", "expected an integer id");
  }

  void readFeature(const json& feature, std::size_t index, std::vector<RawLanelet>& lanelets) {
    const std::string where = "features[" + std::to_string(index) + "]";
    if (!feature.is_object() || feature.value("type", json()) != "Feature") {
      fail(where, "expected a Feature object");
    }
    const json properties = feature.value("properties", json());
    const std::string type = stringProperty(properties, "type", where);
    const std::string subtype = stringProperty(properties, "subtype", where);
    const std::optional<std::uint64_t> id = featureId(feature, where);
    std::vector<core::Polyline2> parts = lines(feature.value("geometry", json()), where + ".geometry");
    if (parts.empty()) {
      map_.warnings.push_back(path_ + ": " + where + ": no LineString/MultiLineString geometry, skipped");
      return;
    }
    if (type == "lanelet") {
      if (!options_.load_lanes || !isDrivableLaneletSubtype(subtype)) return;
      if (!id) fail(where, "lanelet without an id");
      if (parts.size() < 2 || parts.size() > 3 || parts[0].size() < 2 || parts[1].size() < 2) {
        fail(where + ".geometry", "a lanelet needs [left, right(, centre)] with >= 2 points each");
      }
      RawLanelet raw;
      raw.id = *id;
      raw.left = std::move(parts[0]);
      raw.right = std::move(parts[1]);
      if (parts.size() == 3) raw.centre = std::move(parts[2]);
      raw.bidirectional = isTwoWayValue(stringProperty(properties, "one_way", where));
      if (properties.is_object() && properties.contains("successors")) {
        const json& successors = properties["successors"];
        if (!successors.is_array()) fail(where + ".properties.successors", "expected an array");
        raw.successors.emplace();
        for (const json& s : successors) {
          if (!s.is_number_integer()) fail(where + ".properties.successors", "expected integer ids");
          raw.successors->push_back(s.get<std::uint64_t>());
        }
      }
      lanelets.push_back(std::move(raw));
      return;
    }
    if (!type.empty() && !isMarkingWayType(type)) return;  // curbstone, virtual, ...
    const core::MarkingType marking_type =
        markingTypeFromSubtype(subtype, options_.mixed_double_line_type);
    for (std::size_t k = 0; k < parts.size(); ++k) {
      if (parts[k].size() < 2) {
        map_.warnings.push_back(path_ + ": " + where + ": line with fewer than 2 points skipped");
        continue;
      }
      core::MapMarking marking;
      marking.type = marking_type;
      marking.points = std::move(parts[k]);
      if (id && k == 0) {
        marking.id = *id;
      } else {
        missing_id_.push_back(map_.markings.size());
      }
      map_.markings.push_back(std::move(marking));
    }
  }

  /// Markings without an id of their own (no feature id, or the 2nd.. line of a
  /// MultiLineString) get fresh ids above every id in the file.
  void assignMissingIds() {
    std::uint64_t next = 1;
    for (const core::MapMarking& m : map_.markings) next = std::max(next, m.id + 1);
    for (const std::size_t index : missing_id_) map_.markings[index].id = next++;
  }

  std::string path_;
  MapLoadOptions options_;
  std::optional<UtmProjector> projector_;
  std::vector<std::size_t> missing_id_;
  MapData map_;
};

}  // namespace

MapData readGeoJsonMap(const std::string& path, const MapLoadOptions& options) {
  return GeoJsonReader(path, options).read();
}

}  // namespace lanegeo::io::detail
