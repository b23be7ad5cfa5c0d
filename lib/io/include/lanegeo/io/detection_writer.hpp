// Streaming writer of detections.jsonl. Each marking is written as
// {"id": <index in frame>, "type": "solid"|"dashed"|"unknown", "points": [[x, y], ...]},
// plus "confidence" when it is not 1.
#pragma once

#include <fstream>
#include <optional>
#include <string>

#include "lanegeo/io/detection_frame.hpp"

namespace lanegeo::io {

/// "solid" / "dashed" / "unknown".
const char* detectionTypeName(core::MarkingType type);

class DetectionWriter {
 public:
  explicit DetectionWriter(const std::string& path);  // throws IoError when it cannot open
  /// Throws IoError when the frame would not read back: non-finite values, a polyline with
  /// < 2 points, a stamp not after the previous frame's.
  void write(const DetectionFrame& frame);
  void close();  // flushes; throws IoError on a write error
  ~DetectionWriter();

  DetectionWriter(const DetectionWriter&) = delete;
  DetectionWriter& operator=(const DetectionWriter&) = delete;

 private:
  std::string path_;
  std::ofstream out_;
  std::optional<double> last_stamp_;
  std::size_t frames_written_ = 0;
};

}  // namespace lanegeo::io
