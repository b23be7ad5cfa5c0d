// Helpers shared by the lanegeo_io tests: temporary directories, files, the shared data dir.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <random>
#include <string>

#include "lanegeo/io/io_error.hpp"

/// Expects `part` inside the string `text` (an error message), printing the message if not.
#define EXPECT_CONTAINS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << "message: " << (text)

namespace lanegeo::io::test {

/// A fresh directory under the system temp dir, removed when the object dies.
class TempDir {
 public:
  TempDir() {
    std::random_device seed_source;  // only names the directory; test data stays seeded
    const auto base = std::filesystem::temp_directory_path();
    for (int attempt = 0; attempt < 100; ++attempt) {
      path_ = base / ("lanegeo_io_test_" + std::to_string(seed_source()));
      if (std::filesystem::create_directory(path_)) return;
    }
    throw std::runtime_error("cannot create a temp dir");
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline std::string writeFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  return path;
}

/// The shared maps' directory, or nullopt (the caller skips) when it is absent.
inline std::optional<std::string> dataDir() {
  const char* env = std::getenv("LANEGEO_DATA_DIR");
  std::string dir = env ? env : "../shared/data";
  if (!std::filesystem::is_directory(dir)) return std::nullopt;
  return dir;
}

/// Runs `f`, expects an IoError, and returns its message ("" and a failure if none).
inline std::string ioErrorMessage(const std::function<void()>& f) {
  try {
    f();
  } catch (const IoError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected IoError, got another exception: " << e.what();
    return "";
  }
  ADD_FAILURE() << "expected IoError, nothing was thrown";
  return "";
}

}  // namespace lanegeo::io::test
