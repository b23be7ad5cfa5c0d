// The one error type of lanegeo_io: every message names the file, the element or line,
// and the reason, e.g. "map.osm: way 4711: missing node reference 12" or
// "detections.jsonl:17: markings[2].points[0]: expected [x, y] numbers".
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace lanegeo::io {

class IoError : public std::runtime_error {
 public:
  /// `where` names the element ("way 4711", "projection.type"); may be empty.
  IoError(std::string file, std::string where, std::string reason);
  /// Line-numbered form (line counts from 1): "<file>:<line>: <where>: <reason>".
  IoError(std::string file, std::size_t line, std::string where, std::string reason);

  const std::string& file() const { return file_; }
  std::size_t line() const { return line_; }  // 0 when not line-based
  const std::string& where() const { return where_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  std::size_t line_ = 0;
  std::string where_;
  std::string reason_;
};

}  // namespace lanegeo::io
