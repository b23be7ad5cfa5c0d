// libFuzzer target: a lanegeo_msgs/LoadMap_Request sample (CDR payload) through the
// service's type support, the request conversion of its DDS nodes and service::loadMap
// in the sandbox of map_jail.hpp ('@' in map_url stands for the sandbox root). Oracle:
// never throws; a success is a jailed file and carries a map.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "cdr_fuzz.hpp"
#include "lanegeo/dds/type_support.hpp"
#include "lanegeo_msgs/srv/LoadMapPubSubTypes.h"
#include "map_jail.hpp"
#include "report_msgs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lanegeo;
  static lanegeo::dds::GuardedTypeSupport<lanegeo_msgs::srv::LoadMap_RequestPubSubType> type;
  lanegeo_msgs::srv::LoadMap_Request msg;
  if (!fuzz::deserializeSample(type, data, size, msg)) return 0;
  service::MapRequest request = service::fromRequestMsg(msg);
  request.url = fuzz::jailPath(request.url);
  const service::MapLoadOutcome out = service::loadMap(request, fuzz::mapJail().maps, core::LaneMapConfig{});
  if (out.result == service::MapLoadResult::Success) {
    if (!out.map || !out.map->map) std::abort();
    fuzz::requireJailed(out.map->path);
  }
  return 0;
}
