// The sandbox of the load_map fuzz targets (tests/fuzz/): a directory tree made once per
// process, with maps.allowed_dirs = <root>/maps, a small valid map and a too large one in
// it, a map outside it, and symlinks leading in and out:
//   <root>/maps/ok.osm  big.osm  sub/  in_link -> ok.osm  out_link -> ../outside/secret.osm
//   <root>/maps/out_dir -> ../outside      <root>/outside/secret.osm
// An input names paths under the sandbox with '@' (replaced by <root>), e.g.
// "@/maps/../outside/secret.osm"; the dictionary holds such pieces.
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "lanegeo/service/map_store.hpp"

namespace lanegeo::fuzz {

inline constexpr double kJailMaxFileMb = 0.001;  // 1000 bytes: big.osm is above it

struct MapJail {
  std::filesystem::path root;
  service::MapsConfig maps;
};

inline const MapJail& mapJail() {
  static const MapJail jail = [] {
    namespace fs = std::filesystem;
    MapJail j;
    std::error_code ec;
    const fs::path base = fs::is_directory("/dev/shm", ec) ? fs::path("/dev/shm") : fs::temp_directory_path();
    j.root = base / ("lanegeo_fuzz_jail_" + std::to_string(::getpid()));
    fs::remove_all(j.root, ec);
    fs::create_directories(j.root / "maps" / "sub");
    fs::create_directories(j.root / "outside");
    const std::string map =
        "<?xml version='1.0'?><osm version='0.6'>"
        "<node id='1' lat='49.0' lon='8.4'/><node id='2' lat='49.0001' lon='8.4'/>"
        "<way id='10'><nd ref='1'/><nd ref='2'/><tag k='type' v='line_thin'/>"
        "<tag k='subtype' v='solid'/></way></osm>\n";
    std::ofstream(j.root / "maps" / "ok.osm") << map;
    std::ofstream(j.root / "outside" / "secret.osm") << map;
    std::ofstream(j.root / "maps" / "big.osm") << map << std::string(2000, ' ');
    fs::create_symlink("ok.osm", j.root / "maps" / "in_link");
    fs::create_symlink("../outside/secret.osm", j.root / "maps" / "out_link");
    fs::create_directory_symlink("../outside", j.root / "maps" / "out_dir");
    j.maps.allowed_dirs = {(j.root / "maps").string()};
    j.maps.max_file_mb = kJailMaxFileMb;
    j.maps.projection.origin = {49.0, 8.4};
    static const std::string root_text = j.root.string();
    std::atexit([] {
      std::error_code e;
      std::filesystem::remove_all(root_text, e);
    });
    return j;
  }();
  return jail;
}

/// `input` with every '@' replaced by the sandbox root.
inline std::string jailPath(const std::string& input) {
  const std::string root = mapJail().root.string();
  std::string out;
  for (const char c : input) {
    if (c == '@') out += root; else out += c;
  }
  return out;
}

/// The policy's promise, checked on a successful outcome: the canonical path it returns is
/// a regular file inside <root>/maps, at most maps.max_file_mb large. Aborts otherwise.
inline void requireJailed(const std::string& canonical) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path real = fs::canonical(canonical, ec);
  const std::string inside = (mapJail().root / "maps").string() + "/";
  if (ec || real.string() != canonical || canonical.compare(0, inside.size(), inside) != 0) std::abort();
  if (!fs::is_regular_file(real) || static_cast<double>(fs::file_size(real)) > kJailMaxFileMb * 1e6) std::abort();
}

}  // namespace lanegeo::fuzz
