// MapData -> GeoJSON FeatureCollection (see map_writer.hpp for the layout).
#include <optional>

#include "lanegeo/io/marking_tags.hpp"
#include "map_validation.hpp"
#include "map_writers.hpp"
#include "parse_number.hpp"
#include "text_sink.hpp"

namespace lanegeo::io::detail {
namespace {

class GeoJsonWriter {
 public:
  GeoJsonWriter(const std::string& path, const Projection& projection)
      : sink_(path), local_(projection.type == Projection::Type::Local),
        projector_(projection.origin) {}

  void write(const MapData& map) {
    sink_.text += "{\"type\": \"FeatureCollection\", \"features\": [\n";
    for (const core::MapMarking& m : map.markings) {
      beginFeature(m.id);
      sink_.text += "\"properties\": {\"type\": \"line_thin\"";
      if (const std::optional<std::string> subtype = subtypeFromMarkingType(m.type)) {
        sink_.text += ", \"subtype\": \"" + *subtype + "\"";
      }
      sink_.text += "}, \"geometry\": {\"type\": \"LineString\", \"coordinates\": ";
      appendLine(m.points);
      sink_.text += "}}";
      sink_.maybeFlush();
    }
    for (const Lane& lane : map.lanes) {
      beginFeature(lane.id);
      sink_.text += "\"properties\": {\"type\": \"lanelet\", \"subtype\": \"road\", \"one_way\": \"";
      sink_.text += lane.bidirectional ? "no" : "yes";
      sink_.text += "\", \"successors\": [";
      for (std::size_t i = 0; i < lane.successors.size(); ++i) {
        if (i > 0) sink_.text += ", ";
        sink_.text += std::to_string(lane.successors[i]);
      }
      sink_.text += "]}, \"geometry\": {\"type\": \"MultiLineString\", \"coordinates\": [";
      appendLine(lane.left);
      sink_.text += ", ";
      appendLine(lane.right);
      sink_.text += ", ";
      appendLine(lane.centre);
      sink_.text += "]}}";
      sink_.maybeFlush();
    }
    sink_.text += "\n]}\n";
    sink_.finish();
  }

 private:
  void beginFeature(std::uint64_t id) {
    sink_.text += first_ ? "" : ",\n";
    first_ = false;
    sink_.text += "{\"type\": \"Feature\", \"id\": " + std::to_string(id) + ", ";
  }

  void appendLine(const core::Polyline2& line) {
    std::string& t = sink_.text;
    t += '[';
    for (std::size_t i = 0; i < line.size(); ++i) {
      if (i > 0) t += ", ";
      t += '[';
      if (local_) {
        appendShortest(t, line[i].x());
        t += ", ";
        appendShortest(t, line[i].y());
      } else {
        const GeoPoint geo = projector_.reverse(line[i]);
        appendShortest(t, geo.lon_deg);
        t += ", ";
        appendShortest(t, geo.lat_deg);
      }
      t += ']';
    }
    t += ']';
  }

  TextSink sink_;
  bool local_;
  UtmProjector projector_;
  bool first_ = true;
};

}  // namespace

void writeGeoJsonMap(const std::string& path, const MapData& map, const Projection& projection) {
  validateMapForWriting(map, path);
  GeoJsonWriter(path, projection).write(map);
}

}  // namespace lanegeo::io::detail
