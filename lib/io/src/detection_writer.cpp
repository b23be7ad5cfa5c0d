#include "lanegeo/io/detection_writer.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

#include "lanegeo/io/io_error.hpp"
#include "parse_number.hpp"

namespace lanegeo::io {

const char* detectionTypeName(core::MarkingType type) {
  switch (type) {
    case core::MarkingType::Solid:
      return "solid";
    case core::MarkingType::Dashed:
      return "dashed";
    case core::MarkingType::Unknown:
      break;
  }
  return "unknown";
}

DetectionWriter::DetectionWriter(const std::string& path) : path_(path), out_(path) {
  if (!out_) throw IoError(path, "", "cannot open the file for writing");
}

void DetectionWriter::write(const DetectionFrame& frame) {
  const std::string where = "frame " + std::to_string(frames_written_);
  if (!std::isfinite(frame.stamp)) throw IoError(path_, where, "non-finite stamp");
  if (last_stamp_ && !(frame.stamp > *last_stamp_)) {
    throw IoError(path_, where, "stamp not after the previous frame's");
  }
  std::string line = "{\"stamp\": ";
  detail::appendShortest(line, frame.stamp);
  line += ", \"frame_id\": " + nlohmann::json(frame.frame_id).dump() + ", \"markings\": [";
  for (std::size_t i = 0; i < frame.markings.size(); ++i) {
    const core::DetectedMarking& m = frame.markings[i];
    const std::string at = where + " markings[" + std::to_string(i) + "]";
    if (m.points.size() < 2) throw IoError(path_, at, "polyline with fewer than 2 points");
    if (!(m.confidence >= 0.0F && m.confidence <= 1.0F)) throw IoError(path_, at, "confidence not in [0, 1]");
    if (i > 0) line += ", ";
    line += "{\"id\": " + std::to_string(i) + ", \"type\": \"" + detectionTypeName(m.type) + "\"";
    if (m.confidence != 1.0F) {
      line += ", \"confidence\": ";
      detail::appendShortest(line, static_cast<double>(m.confidence));
    }
    line += ", \"points\": [";
    for (std::size_t k = 0; k < m.points.size(); ++k) {
      if (!m.points[k].allFinite()) throw IoError(path_, at, "non-finite point");
      if (k > 0) line += ", ";
      line += '[';
      detail::appendShortest(line, m.points[k].x());
      line += ", ";
      detail::appendShortest(line, m.points[k].y());
      line += ']';
    }
    line += "]}";
  }
  line += "]}\n";
  out_ << line;
  if (!out_) throw IoError(path_, where, "write error");
  last_stamp_ = frame.stamp;
  ++frames_written_;
}

void DetectionWriter::close() {
  if (!out_.is_open()) return;
  out_.close();
  if (out_.fail()) throw IoError(path_, "", "write error");
}

DetectionWriter::~DetectionWriter() {
  if (out_.is_open()) out_.close();  // errors are reported by close(), never by a destructor
}

}  // namespace lanegeo::io
