// The fleet service's edge, in core and service types only: vehicles announced by
// discovery, per-vehicle inputs and outputs under the vehicle's namespace, the fleet's own
// load_map and /diagnostics, and the shards' channel (this shard's announcement, the other
// shards' liveliness, the vehicles' track snapshots). FleetNode is the DDS implementation;
// tests use a fake.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lanegeo/core/track_snapshot.hpp"
#include "lanegeo/service/service_edge.hpp"
#include "lanegeo/service/service_stats.hpp"

namespace lanegeo::service {

struct VehicleCallbacks {
  // Called on the edge's receive threads: must only copy and return.
  std::function<void(const core::StampedPose&)> on_odometry;
  std::function<void(core::DetectionFrame&&)> on_detections;
  std::function<void(const InitialPoseRequest&)> on_initial_pose;
  /// Input samples lost in transit (gaps in a best-effort writer's sequence numbers).
  std::function<void(std::uint64_t)> on_odometry_lost;
  std::function<void(std::uint64_t)> on_detections_lost;
};

/// One vehicle's track as the shard serving it publishes it (lanegeo/fleet/state).
struct VehicleSnapshot {
  std::string vehicle;  // namespace, "/car17"
  std::string shard;    // the shard that published it
  core::TrackSnapshot track;
};

/// One shard's summary (lanegeo/fleet/status), built by FleetService::publishFleetStatus.
struct ShardStatusReport {
  std::string shard_id;
  double stamp = 0.0;  // system clock (s)
  std::uint32_t vehicles = 0;  // served now
  std::uint32_t shards_live = 0;
  std::uint64_t vehicles_admitted = 0;
  std::uint64_t vehicles_retired = 0;
  std::uint64_t frames_processed = 0;  // of the vehicles served now
  double frames_per_s = 0.0;           // over the last period
  std::array<std::uint64_t, static_cast<std::size_t>(DropReason::kCount)> dropped{};  // by DropReason
  LatencySummary latency;     // receipt -> pose published, the last period's frames
  LatencySummary processing;  // the method's time, the same frames
  std::uint64_t handovers_warm = 0;  // vehicles taken over from another shard's snapshot
  std::uint64_t handovers_cold = 0;  // taken over with no usable snapshot
  std::uint64_t handed_over = 0;     // lost to another shard
};

struct FleetCallbacks {
  /// A vehicle's lane_markings writer was discovered (namespace normalised, "/car17").
  /// Called on the discovery thread: must only copy and return.
  std::function<void(const std::string& ns)> on_vehicle_seen;
  std::function<void(const MapRequest&, const RequestId&)> on_map_request;
  /// A shard announced itself or became alive again / lost its liveliness or left (this
  /// shard's own announcement included). Listener threads: must only copy and return.
  std::function<void(const std::string& shard)> on_shard_alive;
  std::function<void(const std::string& shard)> on_shard_gone;
  /// A vehicle's snapshot from any shard (this one's included). Listener thread.
  std::function<void(VehicleSnapshot&&)> on_snapshot;
};

class FleetEdge {
 public:
  virtual ~FleetEdge() = default;
  /// The vehicle's readers (odometry, lane_markings, initialpose) and writers
  /// (georeferenced_pose, lanegeo/status, tf) under `ns`; destroying the returned output
  /// deletes them all.
  virtual std::unique_ptr<SessionOutput> addVehicle(const std::string& ns, VehicleCallbacks callbacks) = 0;
  /// One /diagnostics sample: one status per vehicle, then the fleet summary.
  virtual void publishDiagnostics(const std::vector<DiagnosticsReport>& reports) = 0;
  /// A served vehicle's track on lanegeo/fleet/state (kept for late readers).
  virtual void publishSnapshot(const VehicleSnapshot& snapshot) = 0;
  /// This shard's summary on lanegeo/fleet/status (default: not published).
  virtual void publishFleetStatus(const ShardStatusReport& /*status*/) {}
  virtual bool sendReply(const RequestId& request, const MapReply& reply,
                         std::chrono::milliseconds wait) = 0;
  virtual std::string describe() const = 0;
};

using FleetEdgeFactory = std::function<std::unique_ptr<FleetEdge>(const ServiceConfig&, FleetCallbacks)>;

}  // namespace lanegeo::service
