#include "lanegeo/service/map_requests.hpp"

#include <cmath>

#include "lanegeo/service/load_map_admission.hpp"

namespace lanegeo::service {

namespace {
constexpr std::chrono::milliseconds kPollPeriod{100};  // stop-flag check
}  // namespace

void MapRequestQueue::push(const MapRequest& request, const RequestId& id) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (requests_.size() >= kCapacity) {
      dropped_++;
      return;
    }
    requests_.push_back({request, id, std::chrono::steady_clock::now()});
  }
  cv_.notify_one();
}

std::optional<PendingMapRequest> MapRequestQueue::pop(std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait_for(lock, timeout, [this] { return !requests_.empty(); });
  if (requests_.empty()) return std::nullopt;
  PendingMapRequest out = std::move(requests_.front());
  requests_.pop_front();
  return out;
}

std::shared_ptr<const LoadedMap> loadStartupMap(const ServiceConfig& config) {
  if (config.maps.startup.empty()) return nullptr;
  MapRequest startup;
  startup.url = config.maps.startup;
  const MapLoadOutcome out = loadMap(startup, config.maps, config.localizer.map);
  if (out.result != MapLoadResult::Success) {
    throw std::runtime_error("maps.startup: " + std::string(toString(out.result)) + ": " + out.message);
  }
  return out.map;
}

MapReply serveMapRequest(const MapRequest& request, const ServiceConfig& config, MapStore& maps,
                         ServiceStats& stats) {
  stats.map_requests++;
  const MapLoadOutcome out = loadMap(request, config.maps, config.localizer.map);
  MapReply reply;
  reply.result = out.result;
  reply.message = out.message;
  if (out.result == MapLoadResult::Success) {
    maps.set(out.map);  // a failed load keeps the previous map serving
    reply.markings = static_cast<std::uint32_t>(out.map->markings);
    reply.length_m = out.map->length_m;
  } else {
    stats.map_requests_failed++;
  }
  return reply;
}

std::string describeMap(const std::shared_ptr<const LoadedMap>& m) {
  if (!m) return "no map loaded (load one with the load_map service)";
  return m->path + ": " + std::to_string(m->markings) + " markings, " +
         std::to_string(static_cast<long>(std::lround(m->length_m))) + " m";
}

void mapLoop(MapRequestQueue& queue, const std::atomic<bool>& running, const ServiceConfig& config,
             MapStore& maps, ServiceStats& stats, const ReplySender& reply) {
  LoadMapAdmission admission(config.maps);
  const std::chrono::milliseconds wait(static_cast<long>(config.reply_wait_ms));
  while (running) {
    const auto pending = queue.pop(kPollPeriod);
    const std::uint64_t dropped = queue.takeDropped();
    stats.map_requests += dropped;
    stats.map_requests_failed += dropped;
    if (!pending) continue;
    const AdmissionDecision decision = admission.admit(pending->arrival);
    if (decision.admission != Admission::Admitted) {
      stats.map_requests++;
      stats.map_requests_failed++;
      MapReply refused;
      refused.result = MapLoadResult::UndefinedFailure;
      refused.message = decision.message;
      reply(pending->id, refused, wait);
      continue;
    }
    const MapReply r = serveMapRequest(pending->request, config, maps, stats);
    reply(pending->id, r, wait);
    admission.answered(LoadMapAdmission::Clock::now());
  }
}

}  // namespace lanegeo::service
