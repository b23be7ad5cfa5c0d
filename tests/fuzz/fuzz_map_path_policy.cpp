// libFuzzer target: the load_map path policy, service::resolveMapPath, in a sandbox
// (map_jail.hpp; '@' in the input stands for the sandbox root). Oracle: a path it accepts
// is canonical, inside maps.allowed_dirs and within maps.max_file_mb.
#include <cstddef>
#include <cstdint>
#include <string>

#include "lanegeo/service/map_store.hpp"
#include "map_jail.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lanegeo;
  const std::string url = fuzz::jailPath(std::string(reinterpret_cast<const char*>(data), size));
  const service::MapLoadOutcome out = service::resolveMapPath(url, fuzz::mapJail().maps);
  if (out.result == service::MapLoadResult::Success) fuzz::requireJailed(out.message);
  return 0;
}
