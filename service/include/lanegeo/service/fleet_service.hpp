// lanegeo-service --fleet: many vehicles in one process.
//   discovery -> admit the vehicle (allow-list, pattern, max_vehicles) -> its session
//   (odometry buffer, Localizer, counters) and its DDS entities under its namespace
//   listeners -> session odometry / SessionScheduler queue (copies only)
//   worker pool (service.workers): frames of one vehicle in order, vehicles in turn
//   one immutable map shared by all sessions; load_map swaps it between frames
//   housekeeping: admits, retires vehicles silent for fleet.idle_timeout_s, /diagnostics
//   shards (fleet_shards.cpp): every discovered vehicle is known; this shard serves those
//   whose rendezvous owner over the live shards it is; on a change of the live set it
//   hands lost vehicles over (a final snapshot, then their entities deleted) and admits
//   gained ones, which warm-start at their first frame from the newest snapshot read;
//   every served vehicle's track goes out each fleet.snapshot_period_s
#pragma once

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <regex>
#include <shared_mutex>
#include <set>
#include <thread>

#include "lanegeo/service/fleet_edge.hpp"
#include "lanegeo/service/map_requests.hpp"
#include "lanegeo/service/map_store.hpp"
#include "lanegeo/service/service_config.hpp"
#include "lanegeo/service/session_scheduler.hpp"
#include "lanegeo/service/shard_membership.hpp"
#include "lanegeo/service/vehicle_session.hpp"

namespace lanegeo::service {

/// Whether the fleet config admits namespace `ns` ("/car17"): allow-list or pattern
/// (either, when both are set; any when neither is).
bool admitsVehicle(const FleetConfig& fleet, const std::string& ns);

struct FleetCounters {
  std::atomic<std::uint64_t> vehicles_admitted{0};
  std::atomic<std::uint64_t> vehicles_retired{0};
  std::atomic<std::uint64_t> vehicles_refused{0};  // not admitted, or beyond max_vehicles
  std::atomic<std::uint64_t> vehicles_handed_over{0};  // lost to another shard (final snapshot sent)
  std::atomic<std::uint64_t> warm_starts{0};  // first frame continued a snapshot's track
  std::atomic<std::uint64_t> cold_starts{0};  // first frame without a usable snapshot
  std::atomic<std::uint64_t> handovers_warm{0};  // warm starts from another shard's snapshot
  std::atomic<std::uint64_t> handovers_cold{0};  // cold starts of a vehicle another shard served
  std::atomic<std::uint64_t> frames_processed{0};  // all vehicles, retired ones included
};

class FleetService {
 public:
  /// Creates the edge (the DDS FleetNode by default) and loads the start-up map.
  explicit FleetService(ServiceConfig config, const FleetEdgeFactory& make_edge = {});
  ~FleetService();

  void start();
  /// Runs the frames already queued, stops the threads. Idempotent.
  void stop();

  /// Namespaces served now, sorted.
  std::vector<std::string> vehicles() const;
  /// A served vehicle's counters (nullptr when it is not served).
  const ServiceStats* vehicleStats(const std::string& ns) const;
  const FleetCounters& counters() const { return counters_; }
  const ServiceStats& fleetStats() const { return fleet_stats_; }  // load_map counters
  std::string profilePath() const { return edge_->describe(); }
  std::string mapSummary() const;
  const std::string& shardId() const { return shards_.self(); }
  /// The live shards as this one sees them, sorted, itself included.
  std::vector<std::string> liveShards() const { return shards_.live(); }

 private:
  struct Vehicle : SessionOutput {
    std::unique_ptr<VehicleSession> session;
    std::mutex edge_mutex;
    std::unique_ptr<SessionOutput> edge;  // null before addVehicle returned and once retired
    std::atomic<bool> first_frame{true};  // the warm start is decided at the first frame
    double published_stamp = -1e300;      // of the last snapshot sent (housekeeping only)
    void publishPose(const core::Estimate& e) override {
      std::lock_guard<std::mutex> lock(edge_mutex);
      if (edge) edge->publishPose(e);
    }
    void publishStatus(const StatusReport& s) override {
      std::lock_guard<std::mutex> lock(edge_mutex);
      if (edge) edge->publishStatus(s);
    }
    void publishTransform(const TransformReport& t) override {
      std::lock_guard<std::mutex> lock(edge_mutex);
      if (edge) edge->publishTransform(t);
    }
    void publishMarkers(const MarkerReport& m) override {
      std::lock_guard<std::mutex> lock(edge_mutex);
      if (edge) edge->publishMarkers(m);
    }
    std::unique_ptr<SessionOutput> takeEdge() {
      std::lock_guard<std::mutex> lock(edge_mutex);
      return std::move(edge);
    }
  };
  void onVehicleSeen(const std::string& ns);
  void process(const std::string& ns, QueuedFrame&& frame);
  void admitPending();
  void admit(const std::string& ns);
  /// Takes the vehicle out: no more frames, its entities deleted; the session is returned.
  std::unique_ptr<Vehicle> removeVehicle(const std::string& ns);
  void retireIdle();
  // fleet_shards.cpp
  /// False while a starting shard may not know the live shards yet (fleet.join_grace_s).
  bool joined();
  void rebalance();
  void handOver(const std::string& ns);
  void publishSnapshots();
  void onSnapshot(VehicleSnapshot&& snapshot);
  void warmStart(const std::string& ns, Vehicle& v, double first_stamp);
  void addShardValues(DiagnosticsReport& fleet) const;
  void publishDiagnostics();
  // fleet_status.cpp
  void publishFleetStatus();
  void housekeepingLoop();

  ServiceConfig config_;
  MapStore maps_;
  ServiceStats fleet_stats_;
  FleetCounters counters_;
  SessionScheduler scheduler_;
  mutable std::shared_mutex vehicles_mutex_;
  std::map<std::string, std::unique_ptr<Vehicle>> vehicles_;
  std::mutex seen_mutex_;
  std::set<std::string> seen_;  // discovered, not yet known
  std::set<std::string> known_;  // admitted by the config; served here or by another shard (housekeeping)
  ShardMembership shards_;
  std::mutex snapshots_mutex_;
  std::map<std::string, VehicleSnapshot> snapshots_;  // newest per vehicle, read from lanegeo/fleet/state
  MapRequestQueue requests_;
  std::atomic<bool> running_{false};
  // The join (housekeeping thread only): start time, the live set's last change.
  std::chrono::steady_clock::time_point started_{}, live_changed_{};
  std::uint64_t live_generation_ = 0;
  bool joined_ = false;
  std::unique_ptr<FleetEdge> edge_;  // destroyed (explicitly) before the sessions
  std::thread housekeeping_, map_thread_;
  std::chrono::steady_clock::time_point status_since_ = std::chrono::steady_clock::now();  // housekeeping
  std::uint64_t status_frames_ = 0;  // counters_.frames_processed at status_since_ (housekeeping)
};

}  // namespace lanegeo::service
