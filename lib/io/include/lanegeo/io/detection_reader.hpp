// Streaming reader of detections.jsonl: one frame per call, one line in memory at a time.
#pragma once

#include <cstddef>
#include <fstream>
#include <optional>
#include <string>

#include "lanegeo/io/detection_frame.hpp"

namespace lanegeo::io {

class DetectionReader {
 public:
  explicit DetectionReader(const std::string& path);  // throws IoError when it cannot open

  /// Reads the next frame into `frame`; false at the end of the file. Blank lines are
  /// skipped. Throws IoError "<file>:<line>: <field>: <reason>" for a bad line: invalid
  /// JSON, missing or non-numeric stamp, NaN/Inf, a stamp not after the previous one,
  /// a polyline with < 2 points, a point that is not [x, y] numbers, an unknown type.
  bool next(DetectionFrame& frame);

  std::size_t lineNumber() const { return line_number_; }  // line of the last frame read
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ifstream in_;
  std::string line_;
  std::size_t line_number_ = 0;
  std::optional<double> last_stamp_;
};

}  // namespace lanegeo::io
