// OSM XML (JOSM / Lanelet2) -> MapData. Nodes are projected once; ways resolve their node
// references (a missing one is an error); line_thin/line_thick ways become markings;
// lanelet relations of drivable subtypes become lanes.
#include <pugixml.hpp>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <unordered_map>

#include "lane_builder.hpp"
#include "lanegeo/io/io_error.hpp"
#include "lanegeo/io/marking_tags.hpp"
#include "map_readers.hpp"
#include "parse_number.hpp"

namespace lanegeo::io::detail {
namespace {

std::string readWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path, "", "cannot open the file");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw IoError(path, "", "read error");
  return text;
}

std::size_t lineOfOffset(const std::string& path, std::ptrdiff_t offset) {
  const std::string text = readWholeFile(path);  // the parse buffer was modified in place
  const auto end = text.begin() + std::clamp<std::ptrdiff_t>(offset, 0,
                                                             static_cast<std::ptrdiff_t>(text.size()));
  return 1 + static_cast<std::size_t>(std::count(text.begin(), end, '\n'));
}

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

class OsmReader {
 public:
  OsmReader(const std::string& path, const MapLoadOptions& options)
      : path_(path), options_(options) {
    if (options.projection.type == Projection::Type::Utm) {
      projector_.emplace(options.projection.origin);
    }
  }

  MapData read() {
    std::string buffer = readWholeFile(path_);
    pugi::xml_document doc;
    const pugi::xml_parse_result parsed =
        doc.load_buffer_inplace(buffer.data(), buffer.size(), pugi::parse_default,
                                pugi::encoding_utf8);
    if (!parsed) {
      throw IoError(path_, lineOfOffset(path_, parsed.offset), "XML",
                    std::string(parsed.description()) + " (malformed or truncated file)");
    }
    const pugi::xml_node osm = doc.child("osm");
    if (!osm) throw IoError(path_, "", "no <osm> root element");
    readNodes(osm);
    readWays(osm);
    if (options_.load_lanes) readLanelets(osm);
    return std::move(map_);
  }

 private:
  std::uint64_t requireId(const pugi::xml_node& element, const char* what) {
    const auto id = parseId64(element.attribute("id").value());
    if (!id) {
      throw IoError(path_, std::string(what) + " '" + element.attribute("id").value() + "'",
                    "bad or missing id");
    }
    return *id;
  }

  double requireNumber(const char* text, std::uint64_t node_id, const char* field) {
    const auto value = text ? parseFiniteDouble(text) : std::nullopt;
    if (!value) {
      throw IoError(path_, "node " + std::to_string(node_id),
                    text ? std::string("bad number in ") + field + ": '" + text + "'"
                         : std::string("missing ") + field);
    }
    return *value;
  }

  void readNodes(const pugi::xml_node& osm) {
    const bool local = options_.projection.type == Projection::Type::Local;
    const auto children = osm.children("node");
    nodes_.reserve(static_cast<std::size_t>(std::distance(children.begin(), children.end())));
    for (const pugi::xml_node node : osm.children("node")) {
      const std::uint64_t id = requireId(node, "node");
      Eigen::Vector2d xy;
      if (local) {
        xy.x() = requireNumber(tagValue(node, "local_x"), id, "local_x tag");
        xy.y() = requireNumber(tagValue(node, "local_y"), id, "local_y tag");
      } else {
        const pugi::xml_attribute lat = node.attribute("lat");
        const pugi::xml_attribute lon = node.attribute("lon");
        GeoPoint geo{requireNumber(lat ? lat.value() : nullptr, id, "lat"),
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
      if (!nodes_.emplace(id, xy).second) {
        throw IoError(path_, "node " + std::to_string(id), "duplicate node id");
      }
    }
  }

  void readWays(const pugi::xml_node& osm) {
    for (const pugi::xml_node way : osm.children("way")) {
      const std::uint64_t id = requireId(way, "way");
      core::Polyline2 points;
      for (const pugi::xml_node nd : way.children("nd")) {
        const auto ref = parseId64(nd.attribute("ref").value());
        const auto it = ref ? nodes_.find(*ref) : nodes_.end();
        if (it == nodes_.end()) {
          throw IoError(path_, "way " + std::to_string(id),
                        ref ? "missing node reference " + std::to_string(*ref)
                            : std::string("bad node reference '") + nd.attribute("ref").value() + "'");
        }
        points.push_back(it->second);
      }
      const bool untagged = !way.child("tag");
      const std::string type = tagString(way, "type");
      const bool marking = isMarkingWayType(type) || (untagged && options_.untagged_ways_as_unknown);
      if (marking) {
        if (points.size() < 2) {
          map_.warnings.push_back(path_ + ": way " + std::to_string(id) +
                                  ": marking with fewer than 2 nodes skipped");
        } else {
          core::MapMarking m;
          m.id = id;
          m.type = untagged ? core::MarkingType::Unknown
                            : markingTypeFromSubtype(tagString(way, "subtype"),
                                                     options_.mixed_double_line_type);
          m.points = points;
          map_.markings.push_back(std::move(m));
        }
      }
      if (options_.load_lanes && !ways_.emplace(id, std::move(points)).second) {
        throw IoError(path_, "way " + std::to_string(id), "duplicate way id");
      }
    }
  }

  std::vector<std::uint64_t> parseSuccessors(const std::string& text, std::uint64_t id) {
    std::vector<std::uint64_t> ids;
    std::stringstream stream(text);
    std::string item;
    while (std::getline(stream, item, ';')) {
      const auto value = parseId64(item);
      if (!value) {
        throw IoError(path_, "relation " + std::to_string(id),
                      "bad id in lanegeo:successors: '" + item + "'");
      }
      ids.push_back(*value);
    }
    return ids;
  }

  void readLanelets(const pugi::xml_node& osm) {
    std::vector<RawLanelet> lanelets;
    for (const pugi::xml_node relation : osm.children("relation")) {
      if (tagString(relation, "type") != "lanelet") continue;
      const std::uint64_t id = requireId(relation, "relation");
      if (!isDrivableLaneletSubtype(tagString(relation, "subtype"))) continue;
      const std::string where = "relation " + std::to_string(id);
      RawLanelet raw;
      raw.id = id;
      raw.bidirectional = isTwoWayValue(tagString(relation, "one_way"));
      bool has_left = false, has_right = false;
      for (const pugi::xml_node member : relation.children("member")) {
        const std::string role = member.attribute("role").value();
        if (role != "left" && role != "right" && role != "centerline") continue;
        const auto ref = parseId64(member.attribute("ref").value());
        const auto it = ref ? ways_.find(*ref) : ways_.end();
        if (std::strcmp(member.attribute("type").value(), "way") != 0 || it == ways_.end()) {
          throw IoError(path_, where, "missing way reference '" +
                                          std::string(member.attribute("ref").value()) +
                                          "' (role " + role + ")");
        }
        if (role == "left") raw.left = it->second, has_left = true;
        if (role == "right") raw.right = it->second, has_right = true;
        if (role == "centerline") raw.centre = it->second;
      }
      if (!has_left || !has_right || raw.left.size() < 2 || raw.right.size() < 2) {
        map_.warnings.push_back(path_ + ": " + where +
                                ": lanelet without a left and a right bound of >= 2 nodes skipped");
        continue;
      }
      if (const char* successors = tagValue(relation, "lanegeo:successors")) {
        raw.successors = parseSuccessors(successors, id);
      }
      lanelets.push_back(std::move(raw));
    }
    map_.lanes = buildLanes(std::move(lanelets),
                            {options_.centre_spacing_m, options_.successor_tolerance_m});
  }

  std::string path_;
  MapLoadOptions options_;
  std::optional<UtmProjector> projector_;
  std::unordered_map<std::uint64_t, Eigen::Vector2d> nodes_;
  std::unordered_map<std::uint64_t, core::Polyline2> ways_;
  MapData map_;
};

}  // namespace

MapData readOsmMap(const std::string& path, const MapLoadOptions& options) {
  return OsmReader(path, options).read();
}

}  // namespace lanegeo::io::detail
