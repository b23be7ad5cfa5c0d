// A file written through a growing text buffer that is flushed in ~1 MB pieces, so writing a
// large map never holds the whole file in memory (internal header).
#pragma once

#include <fstream>
#include <string>

#include "lanegeo/io/io_error.hpp"

namespace lanegeo::io::detail {

class TextSink {
 public:
  explicit TextSink(const std::string& path) : path_(path), out_(path, std::ios::binary) {
    if (!out_) throw IoError(path, "", "cannot open the file for writing");
    text.reserve(kChunkBytes + 4096);
  }
  /// Call after each element: writes the buffer out once it is large.
  void maybeFlush() {
    if (text.size() >= kChunkBytes) flush();
  }
  void finish() {
    flush();
    out_.close();
    if (out_.fail()) throw IoError(path_, "", "write error");
  }

  std::string text;  // append here

 private:
  static constexpr std::size_t kChunkBytes = 1 << 20;
  void flush() {
    out_.write(text.data(), static_cast<std::streamsize>(text.size()));
    if (!out_) throw IoError(path_, "", "write error");
    text.clear();
  }
  std::string path_;
  std::ofstream out_;
};

}  // namespace lanegeo::io::detail
