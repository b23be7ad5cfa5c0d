#include "osm_element_scanner.hpp"

#include <algorithm>
#include <cstring>

#include "lanegeo/io/io_error.hpp"

namespace lanegeo::io::detail {
namespace {

// Reads grow from 64 kB to 4 MB: a small map costs no 4 MB buffer (zero-filled by resize;
// it made every small file cost milliseconds, tests/fuzz), a large one is read in 4 MB pieces.
constexpr std::size_t kFirstChunkBytes = 64 << 10;
constexpr std::size_t kMaxChunkBytes = 4 << 20;

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

}  // namespace

OsmElementScanner::OsmElementScanner(const std::string& path) : path_(path), in_(path, std::ios::binary) {
  if (!in_) throw IoError(path, "", "cannot open the file");
}

void OsmElementScanner::fail(std::size_t line, const std::string& reason) const {
  throw IoError(path_, line, "XML", reason);
}

bool OsmElementScanner::fill(std::size_t index) {
  while (index >= buffer_.size()) {  // bounded: each pass reads a chunk or ends
    if (!in_) return false;
    const std::size_t old = buffer_.size();
    chunk_bytes_ = chunk_bytes_ == 0 ? kFirstChunkBytes : std::min(2 * chunk_bytes_, kMaxChunkBytes);
    buffer_.resize(old + chunk_bytes_);
    in_.read(buffer_.data() + old, static_cast<std::streamsize>(chunk_bytes_));
    buffer_.resize(old + static_cast<std::size_t>(in_.gcount()));
    if (in_.bad()) throw IoError(path_, "", "read error");
    if (in_.gcount() == 0) return false;
  }
  return true;
}

char OsmElementScanner::at(std::size_t index) { return fill(index) ? buffer_[index] : '\0'; }

void OsmElementScanner::countLines(std::size_t from, std::size_t to) {
  line_ += static_cast<std::size_t>(std::count(buffer_.begin() + static_cast<std::ptrdiff_t>(from),
                                               buffer_.begin() + static_cast<std::ptrdiff_t>(to), '\n'));
}

std::size_t OsmElementScanner::skipPast(std::size_t from, std::string_view end_marker, std::size_t line) {
  for (std::size_t i = from;; ++i) {  // bounded by the file's length
    if (!fill(i + end_marker.size() - 1)) fail(line, "truncated file: unterminated markup");
    if (std::memcmp(buffer_.data() + i, end_marker.data(), end_marker.size()) == 0) {
      return i + end_marker.size();
    }
  }
}

std::size_t OsmElementScanner::endOfTag(std::size_t from, std::size_t line) {
  char quote = '\0';
  for (std::size_t i = from;; ++i) {  // bounded by the file's length
    const char c = at(i);
    if (c == '\0' && !fill(i)) fail(line, "truncated file: unterminated tag");
    if (quote != '\0') {
      if (c == quote) quote = '\0';
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '>') {
      return i + 1;
    }
  }
}

std::size_t OsmElementScanner::endOfElement(std::size_t from, std::size_t line) {
  std::size_t depth = 0;
  std::size_t i = from;
  for (;;) {  // bounded: i advances through the file on every pass
    if (!fill(i)) fail(line, "truncated file: element not closed");
    if (buffer_[i] != '<') {
      ++i;
      continue;
    }
    const char next = at(i + 1);
    if (next == '!' && at(i + 2) == '-' && at(i + 3) == '-') {
      i = skipPast(i + 4, "-->", line);
    } else if (next == '!' && at(i + 2) == '[') {
      i = skipPast(i + 2, "]]>", line);
    } else if (next == '?') {
      i = skipPast(i + 2, "?>", line);
    } else if (next == '/') {
      i = endOfTag(i + 2, line);
      if (depth == 0) fail(line, "unexpected closing tag");
      if (--depth == 0) return i;
    } else {
      const std::size_t end = endOfTag(i + 1, line);
      const bool self_closing = buffer_[end - 2] == '/';
      i = end;
      if (!self_closing) ++depth;
      if (depth == 0) return i;
    }
  }
}

bool OsmElementScanner::next(Element& element) {
  // Drop what was handed out before (earlier views are no longer used), in large steps so
  // the copy stays cheap.
  if (pos_ >= kMaxChunkBytes / 2) {
    buffer_.erase(0, pos_);
    pos_ = 0;
  }
  for (;;) {  // bounded: every pass consumes markup or ends
    std::size_t i = pos_;
    while (fill(i) && isSpace(buffer_[i])) ++i;
    countLines(pos_, i);
    pos_ = i;
    if (!fill(pos_)) {
      if (!in_root_ && !root_closed_) fail(line_, "no <osm> root element (empty or not OSM XML)");
      if (!root_closed_) fail(line_, "truncated file: <osm> is not closed");
      return false;
    }
    if (buffer_[pos_] != '<') {
      fail(line_, root_closed_ ? "content after </osm>" : "unexpected text outside any element");
    }
    const std::size_t start = pos_;
    const char c1 = at(start + 1);
    std::size_t end = 0;
    if (c1 == '?') {
      end = skipPast(start + 2, "?>", line_);
    } else if (c1 == '!' && at(start + 2) == '-' && at(start + 3) == '-') {
      end = skipPast(start + 4, "-->", line_);
    } else if (c1 == '!') {
      end = endOfTag(start + 2, line_);  // <!DOCTYPE ...>
    } else if (root_closed_) {
      fail(line_, "content after </osm>");
    } else if (!in_root_) {
      end = endOfTag(start + 1, line_);
      const std::string_view tag(buffer_.data() + start, end - start);
      if (tag.compare(0, 4, "<osm") != 0 || (tag.size() > 4 && !isSpace(tag[4]) && tag[4] != '>' && tag[4] != '/')) {
        fail(line_, "no <osm> root element (the document starts with another element)");
      }
      in_root_ = true;
      if (buffer_[end - 2] == '/') root_closed_ = true, in_root_ = false;
    } else if (c1 == '/') {
      end = endOfTag(start + 2, line_);
      const std::string_view tag(buffer_.data() + start + 2, end - start - 3);
      if (tag.substr(0, 3) != "osm" || tag.find_first_not_of(" \t\r\n", 3) != std::string_view::npos) {
        fail(line_, "mismatched closing tag </" + std::string(tag) + "> (expected </osm>)");
      }
      in_root_ = false;
      root_closed_ = true;
    } else {
      end = endOfElement(start, line_);
      element.data = buffer_.data() + start;
      element.size = end - start;
      element.line = line_;
      countLines(start, end);
      pos_ = end;
      return true;
    }
    countLines(start, end);
    pos_ = end;
  }
}

}  // namespace lanegeo::io::detail
