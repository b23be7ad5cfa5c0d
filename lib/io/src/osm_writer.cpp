// MapData -> OSM XML in Lanelet2 conventions (see map_writer.hpp for the layout).
#include <optional>
#include <unordered_map>

#include "lanegeo/io/marking_tags.hpp"
#include "map_validation.hpp"
#include "map_writers.hpp"
#include "parse_number.hpp"
#include "text_sink.hpp"

namespace lanegeo::io::detail {
namespace {

struct PolylineKey {
  std::size_t operator()(const core::Polyline2& line) const {
    const std::hash<double> h;
    return h(line.front().x()) ^ (h(line.front().y()) << 1) ^ (h(line.back().x()) << 2) ^
           (h(line.back().y()) << 3) ^ (line.size() << 4);
  }
};

class OsmWriter {
 public:
  OsmWriter(const std::string& path, const Projection& projection)
      : sink_(path), local_(projection.type == Projection::Type::Local),
        projector_(projection.origin) {}

  void write(const MapData& map) {
    sink_.text += "<?xml version='1.0' encoding='UTF-8'?>\n<osm version='0.6' generator='lanegeo'>\n";
    std::uint64_t next_way_id = 1;
    std::unordered_map<core::Polyline2, std::uint64_t, PolylineKey> marking_ways;
    for (const core::MapMarking& m : map.markings) {
      next_way_id = std::max(next_way_id, m.id + 1);
      marking_ways.emplace(m.points, m.id);
    }
    for (const core::MapMarking& m : map.markings) {
      const std::optional<std::string> subtype = subtypeFromMarkingType(m.type);
      std::vector<std::pair<std::string, std::string>> tags{{"type", "line_thin"}};
      if (subtype) tags.emplace_back("subtype", *subtype);
      writeWay(m.id, m.points, tags);
    }
    for (const Lane& lane : map.lanes) {
      // A bound equal to a marking (either direction: the loader orients bounds) is that
      // marking's way, as in Lanelet2 maps; anything else is a `virtual` way of its own.
      const auto boundWay = [&](const core::Polyline2& line, bool may_reuse) {
        if (may_reuse) {
          auto it = marking_ways.find(line);
          if (it == marking_ways.end()) it = marking_ways.find(core::Polyline2(line.rbegin(), line.rend()));
          if (it != marking_ways.end()) return it->second;
        }
        const std::uint64_t id = next_way_id++;
        writeWay(id, line, {{"type", "virtual"}});
        return id;
      };
      const std::uint64_t left = boundWay(lane.left, true);
      const std::uint64_t right = boundWay(lane.right, true);
      const std::uint64_t centre = boundWay(lane.centre, false);
      writeLanelet(lane, left, right, centre);
    }
    sink_.text += "</osm>\n";
    sink_.finish();
  }

 private:
  std::uint64_t writeNode(const Eigen::Vector2d& xy) {
    const std::uint64_t id = next_node_id_++;
    const GeoPoint geo = projector_.reverse(xy);
    std::string& t = sink_.text;
    t += "  <node id='" + std::to_string(id) + "' lat='";
    appendShortest(t, geo.lat_deg);
    t += "' lon='";
    appendShortest(t, geo.lon_deg);
    if (!local_) {
      t += "' />\n";
      return id;
    }
    t += "'>\n    <tag k='local_x' v='";
    appendShortest(t, xy.x());
    t += "' />\n    <tag k='local_y' v='";
    appendShortest(t, xy.y());
    t += "' />\n  </node>\n";
    return id;
  }

  void writeWay(std::uint64_t id, const core::Polyline2& line,
                const std::vector<std::pair<std::string, std::string>>& tags) {
    std::vector<std::uint64_t> nodes;
    nodes.reserve(line.size());
    for (const Eigen::Vector2d& p : line) nodes.push_back(writeNode(p));
    std::string& t = sink_.text;
    t += "  <way id='" + std::to_string(id) + "'>\n";
    for (const std::uint64_t n : nodes) t += "    <nd ref='" + std::to_string(n) + "' />\n";
    for (const auto& [k, v] : tags) t += "    <tag k='" + k + "' v='" + v + "' />\n";
    t += "  </way>\n";
    sink_.maybeFlush();
  }

  void writeLanelet(const Lane& lane, std::uint64_t left, std::uint64_t right,
                    std::uint64_t centre) {
    std::string successors;
    for (const std::uint64_t s : lane.successors) {
      if (!successors.empty()) successors += ';';
      successors += std::to_string(s);
    }
    std::string& t = sink_.text;
    t += "  <relation id='" + std::to_string(lane.id) + "'>\n";
    t += "    <member type='way' ref='" + std::to_string(left) + "' role='left' />\n";
    t += "    <member type='way' ref='" + std::to_string(right) + "' role='right' />\n";
    t += "    <member type='way' ref='" + std::to_string(centre) + "' role='centerline' />\n";
    t += "    <tag k='lanegeo:successors' v='" + successors + "' />\n";
    t += std::string("    <tag k='one_way' v='") + (lane.bidirectional ? "no" : "yes") + "' />\n";
    t += "    <tag k='subtype' v='road' />\n    <tag k='type' v='lanelet' />\n  </relation>\n";
    sink_.maybeFlush();
  }

  TextSink sink_;
  bool local_;
  UtmProjector projector_;
  std::uint64_t next_node_id_ = 1;
};

}  // namespace

void writeOsmMap(const std::string& path, const MapData& map, const Projection& projection) {
  validateMapForWriting(map, path);
  OsmWriter(path, projection).write(map);
}

}  // namespace lanegeo::io::detail
