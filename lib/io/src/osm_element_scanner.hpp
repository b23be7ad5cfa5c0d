// Splits an OSM XML file into the top-level elements under <osm> (node, way, relation, ...)
// while reading it in pieces, so a large map is never held whole in memory (internal header).
// Each element's text is then parsed on its own by pugixml. The scanner itself checks the
// document frame: one <osm> root, properly closed, nothing but markup inside it; a truncated
// file (an element or the root left open) is an error with the line where it started.
#pragma once

#include <cstddef>
#include <fstream>
#include <string>
#include <string_view>

namespace lanegeo::io::detail {

class OsmElementScanner {
 public:
  explicit OsmElementScanner(const std::string& path);  // throws IoError when it cannot open

  struct Element {
    char* data = nullptr;   // "<node .../>" or "<way ...>...</way>", valid (and writable,
    std::size_t size = 0;   // for in-place parsing) until the next call of next()
    std::size_t line = 0;   // line of its first character (from 1)
  };

  /// The next top-level element; false after the closing </osm>. Throws IoError.
  bool next(Element& element);

 private:
  bool fill(std::size_t index);  // makes buffer_[index] readable; false at end of file
  char at(std::size_t index);    // buffer_[index], or '\0' at end of file
  std::size_t skipPast(std::size_t from, std::string_view end_marker, std::size_t line);
  std::size_t endOfTag(std::size_t from, std::size_t line);  // index after the tag's '>'
  std::size_t endOfElement(std::size_t from, std::size_t line);
  void countLines(std::size_t from, std::size_t to);
  [[noreturn]] void fail(std::size_t line, const std::string& reason) const;

  std::string path_;
  std::ifstream in_;
  std::string buffer_;
  std::size_t pos_ = 0;     // next unread index in buffer_
  std::size_t chunk_bytes_ = 0;  // size of the last read (grows to 4 MB)
  std::size_t line_ = 1;    // line at pos_
  bool in_root_ = false;
  bool root_closed_ = false;
};

}  // namespace lanegeo::io::detail
