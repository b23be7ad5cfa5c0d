// FleetService's summary on lanegeo/fleet/status: once per diagnostics period, the served
// vehicles' counters summed, the frames per second and the latency percentiles of the
// frames since the previous summary, and the handovers.
#include "lanegeo/service/fleet_service.hpp"

namespace lanegeo::service {

void FleetService::publishFleetStatus() {
  const auto now = std::chrono::steady_clock::now();
  ShardStatusReport r;
  r.shard_id = shards_.self();
  r.stamp = systemSeconds();
  std::vector<double> latencies, processing;
  {
    std::shared_lock<std::shared_mutex> lock(vehicles_mutex_);
    r.vehicles = static_cast<std::uint32_t>(vehicles_.size());
    for (const auto& [ns, v] : vehicles_) {
      const ServiceStats& s = v->session->stats();
      r.frames_processed += s.frames_processed;
      for (std::size_t k = 0; k < r.dropped.size(); ++k) r.dropped[k] += s.dropped(static_cast<DropReason>(k));
      s.appendLatencies(status_since_, now, latencies);
      s.appendProcessing(status_since_, now, processing);
    }
  }
  r.shards_live = static_cast<std::uint32_t>(shards_.live().size());
  r.vehicles_admitted = counters_.vehicles_admitted;
  r.vehicles_retired = counters_.vehicles_retired;
  const std::uint64_t frames = counters_.frames_processed;
  const double period_s = std::chrono::duration<double>(now - status_since_).count();
  r.frames_per_s = period_s > 0.0 ? static_cast<double>(frames - status_frames_) / period_s : 0.0;
  r.latency = summarizeLatency(std::move(latencies));
  r.processing = summarizeLatency(std::move(processing));
  r.handovers_warm = counters_.handovers_warm;
  r.handovers_cold = counters_.handovers_cold;
  r.handed_over = counters_.vehicles_handed_over;
  status_since_ = now;
  status_frames_ = frames;
  edge_->publishFleetStatus(r);
}

}  // namespace lanegeo::service
