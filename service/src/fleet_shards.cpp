// FleetService's shard part: which known vehicles this shard serves (rendezvous hashing
// over the live shards), handovers with a final snapshot, the periodic snapshots, and the
// warm start of a gained vehicle from the newest snapshot read.
#include <iomanip>
#include <iostream>
#include <sstream>

#include "lanegeo/core/estimate.hpp"
#include "lanegeo/service/fleet_service.hpp"
#include "lanegeo/service/rendezvous.hpp"

namespace lanegeo::service {

namespace {

// Snapshots kept (newest per vehicle) per vehicle this shard may serve, as known_.
constexpr std::size_t kSnapshotsPerServed = 8;

}  // namespace

bool FleetService::joined() {
  if (joined_) return true;
  // A shard that has just started sees only itself until the live shards' announcements
  // arrive (through a discovery server: about a second). Claiming every vehicle meanwhile
  // would serve the others' vehicles twice until then. It waits until it has seen another
  // shard and the live set has not changed for a quarter of join_grace_s, or join_grace_s.
  const auto now = std::chrono::steady_clock::now();
  const std::uint64_t generation = shards_.generation();
  if (generation != live_generation_) {
    live_generation_ = generation;
    live_changed_ = now;
  }
  const auto grace = std::chrono::duration<double>(config_.fleet.join_grace_s);
  const bool settled = shards_.live().size() > 1 && now - live_changed_ >= grace / 4;
  joined_ = settled || now - started_ >= grace;
  return joined_;
}

void FleetService::rebalance() {
  if (!joined()) return;
  std::set<std::string> served;
  {
    std::shared_lock<std::shared_mutex> lock(vehicles_mutex_);
    for (const auto& [ns, v] : vehicles_) served.insert(ns);
  }
  const Reassignment r = reassign(shards_.self(), shards_.live(), known_, served);
  for (const auto& ns : r.lost) handOver(ns);
  for (const auto& ns : r.gained) admit(ns);
}

void FleetService::handOver(const std::string& ns) {
  const std::unique_ptr<Vehicle> v = removeVehicle(ns);
  if (!v) return;
  // The final snapshot: no frame of it runs any more, so this is its last track.
  VehicleSnapshot s{ns, shards_.self(), v->session->lastSnapshot()};
  if (s.track.valid) {
    edge_->publishSnapshot(s);
    onSnapshot(std::move(s));
  }
  counters_.vehicles_handed_over++;
}

void FleetService::publishSnapshots() {
  std::vector<VehicleSnapshot> out;
  {
    std::shared_lock<std::shared_mutex> lock(vehicles_mutex_);
    for (auto& [ns, v] : vehicles_) {
      core::TrackSnapshot t = v->session->lastSnapshot();
      if (!t.valid || !(t.stamp > v->published_stamp)) continue;  // nothing new since the last one
      v->published_stamp = t.stamp;
      out.push_back({ns, shards_.self(), std::move(t)});
    }
  }
  for (const auto& s : out) edge_->publishSnapshot(s);
}

void FleetService::onSnapshot(VehicleSnapshot&& s) {
  std::lock_guard<std::mutex> lock(snapshots_mutex_);
  const auto it = snapshots_.find(s.vehicle);
  if (it == snapshots_.end()) {
    if (snapshots_.size() < kSnapshotsPerServed * config_.fleet.max_vehicles) snapshots_.emplace(s.vehicle, std::move(s));
  } else if (s.track.stamp > it->second.track.stamp) {
    it->second = std::move(s);
  }
}

void FleetService::warmStart(const std::string& ns, Vehicle& v, double first_stamp) {
  core::TrackSnapshot track;
  std::string from;
  {
    std::lock_guard<std::mutex> lock(snapshots_mutex_);
    const auto it = snapshots_.find(ns);
    if (it != snapshots_.end()) {
      track = it->second.track;
      from = it->second.shard;
    }
  }
  const bool warm = track.valid && v.session->warmStart(track, first_stamp, config_.fleet.warm_start_max_age_s);
  (warm ? counters_.warm_starts : counters_.cold_starts)++;
  if (from.empty()) return;  // a vehicle new to the fleet: a cold start is its normal start
  if (from != shards_.self()) (warm ? counters_.handovers_warm : counters_.handovers_cold)++;
  // A handover: say how it went (an operator's first question after a shard died).
  std::ostringstream msg;
  msg << "lanegeo-service: fleet: " << ns << ": " << (warm ? "warm" : "cold") << " start from " << from
      << "'s snapshot of " << std::fixed << std::setprecision(2) << (first_stamp - track.stamp) << " s before its first frame ("
      << core::toString(track.state) << (warm ? ")" : "; older than warm_start_max_age_s, or not usable)") << "\n";
  std::cerr << msg.str();
}

void FleetService::addShardValues(DiagnosticsReport& fleet) const {
  const std::vector<std::string> live = shards_.live();
  std::ostringstream names;
  for (std::size_t k = 0; k < live.size(); ++k) names << (k > 0 ? "," : "") << live[k];
  fleet.values.push_back({"shard_id", shards_.self()});
  fleet.values.push_back({"shards_live", std::to_string(live.size())});
  fleet.values.push_back({"shards", names.str()});
  fleet.values.push_back({"vehicles_handed_over", std::to_string(counters_.vehicles_handed_over.load())});
  fleet.values.push_back({"warm_starts", std::to_string(counters_.warm_starts.load())});
  fleet.values.push_back({"cold_starts", std::to_string(counters_.cold_starts.load())});
}

}  // namespace lanegeo::service
