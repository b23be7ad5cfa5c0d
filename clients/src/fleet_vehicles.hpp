// Many simulated vehicles from one process (`lanegeo fleet-sim`, `lanegeo bench fleet`):
// distinct drives over one map (each its own seed: route, odometry, detections), each
// vehicle replayed under its own namespace (car0 .. carN-1) through one DDS participant,
// a ServiceLink and a Replayer per vehicle on a thread of its own.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "dds_client.hpp"
#include "dds_replayer.hpp"
#include "lanegeo/io/map_data.hpp"
#include "lanegeo/sim/scenarios.hpp"
#include "lanegeo/sim/simulated_drive.hpp"
#include "sim_inputs.hpp"

namespace lanegeo::cli {

struct FleetDriveOptions {
  std::string scenario;  // a scenario of the -hd style (scenarios.hpp); or
  MapDriveOptions map;   // map.map_path: drives over this map file (as loaded; not --aerial)
  std::uint64_t map_seed = sim::kDefaultScenarioSeed;  // scenario: the network's seed
  double km = 0.0;       // > 0: every drive this long (a scenario: a cut of it)
  std::uint64_t first_seed = 1;  // vehicle k drives with seed first_seed + k
};

struct FleetDrives {
  io::MapData map;  // the one map of every drive (the drives' own copies are emptied)
  std::string name;
  std::vector<std::shared_ptr<const sim::SimulatedDrive>> drives;  // one per vehicle
};

/// Simulates `vehicles` drives (on up to two threads). Throws std::invalid_argument (bad
/// scenario or options, a non -hd scenario) or io::IoError (bad map file).
FleetDrives simulateFleetDrives(const FleetDriveOptions& options, std::size_t vehicles);

/// Writes the fleet's map as OSM (local metres, the generated networks' origin), the file
/// a fleet service loads (maps.projection type local). Throws io::IoError.
void writeFleetMap(const FleetDrives& fleet, const std::string& path);

struct FleetRunSettings {
  ReplaySettings replay;         // per vehicle (closed loop, or frames_per_s)
  std::string ns_prefix = "car";  // vehicle k is <prefix>k
  std::chrono::milliseconds discovery_timeout{30000};  // per vehicle, for the service to match
  /// Open loop: vehicle k starts k/N of a frame period after the first (not all at once).
  bool stagger = true;
  /// Open loop: vehicle k also joins k/N of this many seconds after the first, as a fleet's
  /// vehicles connect over time (0: all within the first frame period).
  double join_s = 0.0;
  /// Called once, on a vehicle's thread, when every vehicle has matched (or failed to) and
  /// the first frames are about to go out (the benchmark's kill schedule starts there).
  std::function<void()> on_start;
};

struct VehicleRun {
  std::string ns;                        // "car3"
  ReplayResult replay;
  std::vector<core::StampedPose> poses;  // received, one per stamp, in stamp order
  std::string error;                     // the service did not match, or the replay threw
};

/// Replays drive k under namespace <prefix>k against a running (fleet) service, all
/// vehicles at once, through one participant; returns when every vehicle has finished.
std::vector<VehicleRun> runFleetVehicles(const DdsClientOptions& dds, const FleetDrives& fleet,
                                         const FleetRunSettings& settings);

/// All vehicles of a run together.
struct FleetRunSummary {
  std::size_t vehicles = 0;
  std::size_t failed = 0;  // vehicles with an error
  std::size_t frames_sent = 0;
  std::size_t poses_received = 0;
  std::size_t dropped_by_service = 0;  // closed loop: a status without a pose
  std::size_t timed_out = 0;           // neither pose nor status in time (open loop: no pose)
  std::size_t write_failures = 0;
  std::vector<double> latency_ms;      // every frame's publish -> pose, all vehicles
  std::vector<double> steady_latency_ms;  // the same without each vehicle's first warm-up frames
  /// Frames sent that got no pose (dropped, lost or late) plus write failures.
  std::size_t lost() const { return frames_sent - poses_received + write_failures; }
};
/// `warmup_frames`: the frames each vehicle sent first that steady_latency_ms leaves out
/// (its track's start-up: a large search area, every vehicle at once).
FleetRunSummary summarizeFleetRun(const std::vector<VehicleRun>& runs, std::size_t warmup_frames = 0);

}  // namespace lanegeo::cli
