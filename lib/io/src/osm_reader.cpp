// OSM XML (JOSM / Lanelet2) -> MapData, in one streaming pass: the scanner hands over one
// top-level element at a time, pugixml parses it; nodes are projected at once, ways and
// lanelet relations are kept as id lists and resolved at the end (a missing node or way
// reference is an error), so element order in the file does not matter.
#include <pugixml.hpp>

#include <algorithm>
#include <cstring>
#include <optional>
#include <sstream>
#include <unordered_map>

#include "lane_builder.hpp"
#include "lanegeo/io/io_error.hpp"
#include "lanegeo/io/marking_tags.hpp"
#include "map_readers.hpp"
#include "osm_element_scanner.hpp"
#include "parse_number.hpp"

namespace lanegeo::io::detail {
namespace {

const char* tagValue(const pugi::xml_node& element, const char* key) {
  for (const pugi::xml_node tag : element.children("tag")) {
    if (std::strcmp(tag.attribute("k").value(), key) == 0) return tag.attribute("v").value();
  }
  return nullptr;
}

std::string tagString(const pugi::xml_node& element, const char* key) {
  const char* value = tagValue(element, key);
  return value ? std::string(value) : std::string();
}

struct WayRecord {
  std::vector<std::uint64_t> refs;
  std::optional<std::size_t> marking;  // index in MapData::markings once resolved
  core::Polyline2 points;              // resolved, only for ways a lanelet uses
};

struct LaneletRecord {
  std::uint64_t id = 0;
  std::optional<std::uint64_t> left, right, centre;  // way ids
  bool bidirectional = false;
  std::optional<std::vector<std::uint64_t>> successors;
};

class OsmReader {
 public:
  OsmReader(const std::string& path, const MapLoadOptions& options) : path_(path), options_(options) {
    if (options.projection.type == Projection::Type::Utm) projector_.emplace(options.projection.origin);
  }

  MapData read() {
    OsmElementScanner scanner(path_);
    OsmElementScanner::Element element;
    pugi::xml_document doc;
    while (scanner.next(element)) {  // bounded by the file
      // In place: no copy per element. pugixml keeps line breaks outside attribute values, so
      // the line of an error is still found by counting them.
      const pugi::xml_parse_result parsed =
          doc.load_buffer_inplace(element.data, element.size, pugi::parse_default, pugi::encoding_utf8);
      if (!parsed) {
        char* end = element.data + std::min(element.size, static_cast<std::size_t>(parsed.offset));
        throw IoError(path_, element.line + static_cast<std::size_t>(std::count(element.data, end, '\n')),
                      "XML", std::string(parsed.description()) + " (malformed file)");
      }
      const pugi::xml_node e = doc.first_child();
      if (std::strcmp(e.name(), "node") == 0) readNode(e);
      if (std::strcmp(e.name(), "way") == 0) readWay(e);
      if (std::strcmp(e.name(), "relation") == 0 && options_.load_lanes) readRelation(e);
    }
    resolveWays();
    if (options_.load_lanes) buildLaneData();
    return std::move(map_);
  }

 private:
  std::uint64_t requireId(const pugi::xml_node& element, const char* what) {
    const auto id = parseId64(element.attribute("id").value());
    if (!id) throw IoError(path_, std::string(what) + " '" + element.attribute("id").value() + "'", "bad or missing id");
    return *id;
  }

  double requireNumber(const char* text, std::uint64_t node_id, const char* field) {
    const auto value = text ? parseFiniteDouble(text) : std::nullopt;
    if (!value) {
      throw IoError(path_, "node " + std::to_string(node_id),
                    text ? std::string("bad number in ") + field + ": '" + text + "'" : std::string("missing ") + field);
    }
    return *value;
  }

  void readNode(const pugi::xml_node& node) {
    const std::uint64_t id = requireId(node, "node");
    Eigen::Vector2d xy;
    if (!projector_) {
      xy.x() = requireNumber(tagValue(node, "local_x"), id, "local_x tag");
      xy.y() = requireNumber(tagValue(node, "local_y"), id, "local_y tag");
    } else {
      const pugi::xml_attribute lat = node.attribute("lat"), lon = node.attribute("lon");
      const GeoPoint geo{requireNumber(lat ? lat.value() : nullptr, id, "lat"),
                         requireNumber(lon ? lon.value() : nullptr, id, "lon")};
      if (std::abs(geo.lat_deg) > 90.0 || std::abs(geo.lon_deg) > 180.0) {
        throw IoError(path_, "node " + std::to_string(id), "lat/lon out of range");
      }
      try {
        xy = projector_->forward(geo);
      } catch (const IoError& e) {
        throw IoError(path_, "node " + std::to_string(id), e.reason());
      }
    }
    if (!nodes_.emplace(id, xy).second) throw IoError(path_, "node " + std::to_string(id), "duplicate node id");
  }

  void readWay(const pugi::xml_node& way) {
    const std::uint64_t id = requireId(way, "way");
    WayRecord record;
    for (const pugi::xml_node nd : way.children("nd")) {
      const auto ref = parseId64(nd.attribute("ref").value());
      if (!ref) {
        throw IoError(path_, "way " + std::to_string(id),
                      std::string("bad node reference '") + nd.attribute("ref").value() + "'");
      }
      record.refs.push_back(*ref);
    }
    const bool untagged = !way.child("tag");
    if (isMarkingWayType(tagString(way, "type")) || (untagged && options_.untagged_ways_as_unknown)) {
      core::MapMarking marking;
      marking.id = id;
      marking.type = untagged ? core::MarkingType::Unknown
                              : markingTypeFromSubtype(tagString(way, "subtype"), options_.mixed_double_line_type);
      record.marking = map_.markings.size();
      map_.markings.push_back(std::move(marking));
    }
    if (!ways_.emplace(id, std::move(record)).second) throw IoError(path_, "way " + std::to_string(id), "duplicate way id");
    way_order_.push_back(id);
  }

  void readRelation(const pugi::xml_node& relation) {
    if (tagString(relation, "type") != "lanelet") return;
    const std::uint64_t id = requireId(relation, "relation");
    if (!isDrivableLaneletSubtype(tagString(relation, "subtype"))) return;
    LaneletRecord record;
    record.id = id;
    record.bidirectional = isTwoWayValue(tagString(relation, "one_way"));
    for (const pugi::xml_node member : relation.children("member")) {
      const std::string role = member.attribute("role").value();
      if (role != "left" && role != "right" && role != "centerline") continue;
      const auto ref = parseId64(member.attribute("ref").value());
      if (std::strcmp(member.attribute("type").value(), "way") != 0 || !ref) {
        throw IoError(path_, "relation " + std::to_string(id),
                      "member with role " + role + " is not a way reference");
      }
      (role == "left" ? record.left : role == "right" ? record.right : record.centre) = *ref;
    }
    if (const char* successors = tagValue(relation, "lanegeo:successors")) {
      record.successors.emplace();
      std::stringstream stream(successors);
      std::string item;
      while (std::getline(stream, item, ';')) {  // bounded by the tag's length
        const auto value = parseId64(item);
        if (!value) throw IoError(path_, "relation " + std::to_string(id), "bad id in lanegeo:successors: '" + item + "'");
        record.successors->push_back(*value);
      }
    }
    lanelets_.push_back(std::move(record));
  }

  core::Polyline2 resolve(std::uint64_t way_id, const WayRecord& way) const {
    core::Polyline2 points;
    points.reserve(way.refs.size());
    for (const std::uint64_t ref : way.refs) {
      const auto it = nodes_.find(ref);
      if (it == nodes_.end()) {
        throw IoError(path_, "way " + std::to_string(way_id), "missing node reference " + std::to_string(ref));
      }
      points.push_back(it->second);
    }
    return points;
  }

  void resolveWays() {
    std::vector<bool> keep(map_.markings.size(), true);
    for (const std::uint64_t id : way_order_) {
      WayRecord& way = ways_.at(id);
      core::Polyline2 points = resolve(id, way);  // every way: a missing node is an error
      if (!way.marking) continue;
      if (points.size() < 2) {
        map_.warnings.push_back(path_ + ": way " + std::to_string(id) + ": marking with fewer than 2 nodes skipped");
        keep[*way.marking] = false;
      }
      map_.markings[*way.marking].points = std::move(points);
    }
    std::size_t kept = 0;
    for (std::size_t i = 0; i < map_.markings.size(); ++i) {
      if (!keep[i]) continue;
      if (kept != i) map_.markings[kept] = std::move(map_.markings[i]);  // never self-move
      ++kept;
    }
    map_.markings.resize(kept);
  }

  void buildLaneData() {
    std::vector<RawLanelet> raws;
    raws.reserve(lanelets_.size());
    for (const LaneletRecord& record : lanelets_) {
      const std::string where = "relation " + std::to_string(record.id);
      const auto bound = [&](const std::optional<std::uint64_t>& way_id, const char* role) -> std::optional<core::Polyline2> {
        if (!way_id) return std::nullopt;
        const auto it = ways_.find(*way_id);
        if (it == ways_.end()) {
          throw IoError(path_, where, "missing way reference '" + std::to_string(*way_id) + "' (role " + role + ")");
        }
        return resolve(it->first, it->second);
      };
      RawLanelet raw;
      raw.id = record.id;
      raw.bidirectional = record.bidirectional;
      raw.successors = record.successors;
      std::optional<core::Polyline2> left = bound(record.left, "left"), right = bound(record.right, "right");
      raw.centre = bound(record.centre, "centerline");
      if (!left || !right || left->size() < 2 || right->size() < 2) {
        map_.warnings.push_back(path_ + ": " + where + ": lanelet without a left and a right bound of >= 2 nodes skipped");
        continue;
      }
      raw.left = std::move(*left);
      raw.right = std::move(*right);
      raws.push_back(std::move(raw));
    }
    map_.lanes = buildLanes(std::move(raws),
                            {options_.centre_spacing_m, options_.successor_tolerance_m,
                             options_.max_centre_points, options_.max_lanelet_length_m},
                            path_, map_.warnings);
  }

  std::string path_;
  MapLoadOptions options_;
  std::optional<UtmProjector> projector_;
  std::unordered_map<std::uint64_t, Eigen::Vector2d> nodes_;
  std::unordered_map<std::uint64_t, WayRecord> ways_;
  std::vector<std::uint64_t> way_order_;
  std::vector<LaneletRecord> lanelets_;
  MapData map_;
};

}  // namespace

MapData readOsmMap(const std::string& path, const MapLoadOptions& options) {
  return OsmReader(path, options).read();
}

}  // namespace lanegeo::io::detail
