// Helpers of the libFuzzer targets (tests/fuzz/). The readers under test take file paths,
// as the service and the command line use them, so each input is first written to one
// scratch file of this process (in /dev/shm when it exists: no disk traffic).
//
// The oracle of every target: an input either loads, or fails with the reader's own error
// type (io::IoError naming the file, the element and the reason); anything else escaping
// (another exception, a crash, a sanitizer report, a leak, a hang) is a finding.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

namespace lanegeo::fuzz {

/// This process's scratch file `name` (e.g. "map.osm"); removed at exit.
inline const std::string& scratchPath(const std::string& name) {
  static std::map<std::string, std::string> paths;
  auto it = paths.find(name);
  if (it == paths.end()) {
    std::error_code ec;
    const std::filesystem::path dir = std::filesystem::is_directory("/dev/shm", ec)
                                          ? std::filesystem::path("/dev/shm")
                                          : std::filesystem::temp_directory_path();
    const std::string path =
        (dir / ("lanegeo_fuzz_" + std::to_string(::getpid()) + "_" + name)).string();
    it = paths.emplace(name, path).first;
    static const bool registered = [] {
      std::atexit([] {
        for (const auto& kv : paths) std::remove(kv.second.c_str());
      });
      return true;
    }();
    (void)registered;
  }
  return it->second;
}

/// Writes the input to scratchPath(name) and returns that path.
inline const std::string& writeScratch(const std::string& name, const std::uint8_t* data,
                                       std::size_t size) {
  const std::string& path = scratchPath(name);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) std::abort();  // the harness itself failed (full /dev/shm?): stop loudly
  return path;
}

}  // namespace lanegeo::fuzz
