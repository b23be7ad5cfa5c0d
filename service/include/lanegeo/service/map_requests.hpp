// load_map requests between the edge's listener and the map thread, and the map thread
// itself (shared by the single-vehicle and the fleet service): admit (rate limit and bound
// on pending loads, load_map_admission.hpp), load one at a time, swap atomically on success
// (sessions take the new map at their next frame), reply.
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
  std::chrono::steady_clock::time_point arrival;  // when the edge handed it over
};

/// Requests waiting for the map thread, at most kCapacity: beyond, a request is dropped
/// without a reply (a flood faster than the map thread refuses), counted by takeDropped().
class MapRequestQueue {
 public:
  static constexpr std::size_t kCapacity = 32;

  void push(const MapRequest& request, const RequestId& id);
  /// Waits at most `timeout` for a request (less after wake()).
  std::optional<PendingMapRequest> pop(std::chrono::milliseconds timeout);
  void wake() { cv_.notify_all(); }
  /// Requests dropped since the last call.
  std::uint64_t takeDropped() { return dropped_.exchange(0); }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<PendingMapRequest> requests_;
  std::atomic<std::uint64_t> dropped_{0};
};

/// Loads maps.startup (if configured); throws std::runtime_error naming why it failed.
std::shared_ptr<const LoadedMap> loadStartupMap(const ServiceConfig& config);
/// Loads a requested map; a success swaps it into `maps`. Counts into `stats`.
MapReply serveMapRequest(const MapRequest& request, const ServiceConfig& config, MapStore& maps,
                         ServiceStats& stats);
/// "<path>: N markings, L m", or why there is no map.
std::string describeMap(const std::shared_ptr<const LoadedMap>& map);

using ReplySender = std::function<void(const RequestId&, const MapReply&, std::chrono::milliseconds)>;
/// The map thread: serves `queue` until `running` turns false. A request refused by the
/// admission (maps.max_requests_per_s, request_burst, max_pending_loads) is answered
/// UNDEFINED_FAILURE with the reason and not loaded; refused and dropped requests count as
/// failed requests.
void mapLoop(MapRequestQueue& queue, const std::atomic<bool>& running, const ServiceConfig& config,
             MapStore& maps, ServiceStats& stats, const ReplySender& reply);

}  // namespace lanegeo::service
