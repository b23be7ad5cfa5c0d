// load_map requests between the edge's listener and the map thread, and the map thread
// itself (shared by the single-vehicle and the fleet service): load, swap atomically on
// success (sessions take the new map at their next frame), reply.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>

#include "lanegeo/service/map_store.hpp"
#include "lanegeo/service/service_config.hpp"
#include "lanegeo/service/service_edge.hpp"
#include "lanegeo/service/service_stats.hpp"

namespace lanegeo::service {

struct PendingMapRequest {
  MapRequest request;
  RequestId id;
};

class MapRequestQueue {
 public:
  void push(const MapRequest& request, const RequestId& id);
  /// Waits at most `timeout` for a request (less after wake()).
  std::optional<PendingMapRequest> pop(std::chrono::milliseconds timeout);
  void wake() { cv_.notify_all(); }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<PendingMapRequest> requests_;
};

/// Loads maps.startup (if configured); throws std::runtime_error naming why it failed.
std::shared_ptr<const LoadedMap> loadStartupMap(const ServiceConfig& config);
/// Loads a requested map; a success swaps it into `maps`. Counts into `stats`.
MapReply serveMapRequest(const MapRequest& request, const ServiceConfig& config, MapStore& maps,
                         ServiceStats& stats);
/// "<path>: N markings, L m", or why there is no map.
std::string describeMap(const std::shared_ptr<const LoadedMap>& map);

using ReplySender = std::function<void(const RequestId&, const MapReply&, std::chrono::milliseconds)>;
/// The map thread: serves `queue` until `running` turns false.
void mapLoop(MapRequestQueue& queue, const std::atomic<bool>& running, const ServiceConfig& config,
             MapStore& maps, ServiceStats& stats, const ReplySender& reply);

}  // namespace lanegeo::service
