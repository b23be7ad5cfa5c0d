#include "lanegeo/io/detection_reader.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

#include "lanegeo/io/io_error.hpp"

namespace lanegeo::io {
namespace {

using nlohmann::json;

bool isBlank(const std::string& line) {
  return line.find_first_not_of(" \t\r") == std::string::npos;
}

std::optional<core::MarkingType> parseType(const json& value) {
  if (!value.is_string()) return std::nullopt;
  const std::string& text = value.get_ref<const std::string&>();
  if (text == "solid") return core::MarkingType::Solid;
  if (text == "dashed") return core::MarkingType::Dashed;
  if (text == "unknown") return core::MarkingType::Unknown;
  return std::nullopt;
}

}  // namespace

DetectionReader::DetectionReader(const std::string& path) : path_(path), in_(path) {
  if (!in_) throw IoError(path, "", "cannot open the file");
}

bool DetectionReader::next(DetectionFrame& frame) {
  do {  // skips blank lines; bounded by the file's length
    if (!std::getline(in_, line_)) {
      if (in_.bad()) throw IoError(path_, line_number_, "", "read error");
      return false;
    }
    ++line_number_;
  } while (isBlank(line_));

  const auto fail = [this](const std::string& where, const std::string& reason) {
    throw IoError(path_, line_number_, where, reason);
  };
  json doc;
  try {
    doc = json::parse(line_);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for 1e999
    fail("", std::string("invalid JSON (") + e.what() + ")");
  }
  if (!doc.is_object()) fail("", "expected a JSON object");
  if (!doc.contains("stamp") || !doc["stamp"].is_number()) fail("stamp", "missing or not a number");
  const double stamp = doc["stamp"].get<double>();
  if (!std::isfinite(stamp)) fail("stamp", "not finite");
  if (last_stamp_ && !(stamp > *last_stamp_)) {
    fail("stamp", "goes backwards or repeats (" + std::to_string(stamp) + " after " +
                      std::to_string(*last_stamp_) + ")");
  }
  DetectionFrame parsed;
  parsed.stamp = stamp;
  if (doc.contains("frame_id")) {
    if (!doc["frame_id"].is_string()) fail("frame_id", "expected a string");
    parsed.frame_id = doc["frame_id"].get<std::string>();
  }
  if (!doc.contains("markings") || !doc["markings"].is_array()) {
    fail("markings", "missing or not an array");
  }
  const json& markings = doc["markings"];
  parsed.markings.reserve(markings.size());
  for (std::size_t i = 0; i < markings.size(); ++i) {
    const std::string where = "markings[" + std::to_string(i) + "]";
    const json& m = markings[i];
    if (!m.is_object()) fail(where, "expected an object");
    core::DetectedMarking marking;
    if (m.contains("type")) {
      const std::optional<core::MarkingType> type = parseType(m["type"]);
      if (!type) fail(where + ".type", "expected solid, dashed or unknown");
      marking.type = *type;
    }
    if (m.contains("id") && !m["id"].is_number_integer()) fail(where + ".id", "expected an integer");
    if (m.contains("confidence")) {
      const json& c = m["confidence"];
      const double value = c.is_number() ? c.get<double>() : -1.0;
      if (!(value >= 0.0 && value <= 1.0)) fail(where + ".confidence", "expected a number in [0, 1]");
      marking.confidence = static_cast<float>(value);
    }
    if (!m.contains("points") || !m["points"].is_array()) fail(where + ".points", "missing or not an array");
    const json& points = m["points"];
    if (points.size() < 2) fail(where + ".points", "a polyline needs at least 2 points");
    marking.points.reserve(points.size());
    for (std::size_t k = 0; k < points.size(); ++k) {
      const json& p = points[k];
      const bool ok = p.is_array() && p.size() == 2 && p[0].is_number() && p[1].is_number() &&
                      std::isfinite(p[0].get<double>()) && std::isfinite(p[1].get<double>());
      if (!ok) fail(where + ".points[" + std::to_string(k) + "]", "expected [x, y] numbers");
      marking.points.emplace_back(p[0].get<double>(), p[1].get<double>());
    }
    parsed.markings.push_back(std::move(marking));
  }
  last_stamp_ = stamp;
  frame = std::move(parsed);
  return true;
}

}  // namespace lanegeo::io
