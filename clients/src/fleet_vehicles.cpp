#include "fleet_vehicles.hpp"

#include <algorithm>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <unordered_set>

#include "dds_replay_input.hpp"
#include "dds_service_link.hpp"
#include "lanegeo/io/map_writer.hpp"

namespace lanegeo::cli {

namespace {

constexpr unsigned kSimThreads = 2;

/// Counts vehicles ready (matched or failed); the last one fixes the common start.
class StartGate {
 public:
  StartGate(std::size_t n, std::function<void()> on_start) : left_(n), on_start_(std::move(on_start)) {}
  std::chrono::steady_clock::time_point arriveAndWait() {
    std::unique_lock<std::mutex> lock(mutex_);
    if (--left_ == 0) {
      start_ = std::chrono::steady_clock::now();
      if (on_start_) on_start_();
      cv_.notify_all();
    }
    cv_.wait(lock, [this] { return left_ == 0; });
    return start_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::size_t left_;
  std::function<void()> on_start_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

FleetDrives simulateFleetDrives(const FleetDriveOptions& o, std::size_t vehicles) {
  if (o.scenario.empty() == o.map.map_path.empty())
    throw std::invalid_argument("fleet drives: give a scenario or a map file (one of them)");
  if (o.map.aerial) throw std::invalid_argument("fleet drives: --aerial maps differ per drive (one map is served)");
  FleetDrives fleet;
  fleet.name = o.scenario.empty() ? o.map.map_path : o.scenario;
  std::vector<std::shared_ptr<sim::SimulatedDrive>> drives(vehicles);
  io::MapData file_map;
  MapDriveOptions map_options = o.map;
  if (!o.map.map_path.empty()) {
    file_map = loadDriveMap(o.map);
    if (o.km > 0.0) map_options.length_km = o.km;
  }
  auto simulate = [&](std::size_t k) {
    const std::uint64_t seed = o.first_seed + k;
    if (!o.scenario.empty()) {
      sim::ScenarioOptions so;
      so.length_km = o.km;
      so.drive_seed = seed;
      return sim::simulateScenario(o.scenario, o.map_seed, so);
    }
    return simulateOverMap(file_map, map_options, seed);
  };
  std::vector<std::string> errors(kSimThreads);
  std::vector<std::thread> threads;
  for (unsigned t = 0; t < kSimThreads; ++t) {
    threads.emplace_back([&, t] {
      try {
        for (std::size_t k = t; k < vehicles; k += kSimThreads) drives[k] = std::make_shared<sim::SimulatedDrive>(simulate(k));
      } catch (const std::exception& e) {
        errors[t] = e.what();
      }
    });
  }
  for (auto& th : threads) th.join();
  for (const auto& e : errors) {
    if (!e.empty()) throw std::invalid_argument(e);
  }
  for (std::size_t k = 0; k < vehicles; ++k) {
    if (k == 0) fleet.map = drives[k]->map;
    drives[k]->map = io::MapData{};  // the one map is fleet.map
    fleet.drives.push_back(drives[k]);
  }
  return fleet;
}

void writeFleetMap(const FleetDrives& fleet, const std::string& path) {
  io::writeMap(path, fleet.map, {{io::Projection::Type::Local, kGeneratedNetworkOrigin}, io::MapFormat::Osm});
}

std::vector<VehicleRun> runFleetVehicles(const DdsClientOptions& dds, const FleetDrives& fleet,
                                         const FleetRunSettings& s) {
  const std::size_t n = fleet.drives.size();
  std::vector<VehicleRun> runs(n);
  if (n == 0) return runs;
  const auto participant = makeClientParticipant(dds, "lanegeo_fleet_sim");
  // Entities are created here, on one thread; the vehicles' threads only use them.
  std::vector<std::unique_ptr<ServiceLink>> links;
  std::vector<ReplayInput> inputs;
  for (std::size_t k = 0; k < n; ++k) {
    DdsClientOptions vehicle = dds;
    vehicle.ros_namespace = s.ns_prefix + std::to_string(k);
    runs[k].ns = vehicle.ros_namespace;
    links.push_back(std::make_unique<ServiceLink>(*participant, vehicle, dds::Reliability::BestEffort));
    inputs.push_back(replayInputOf(fleet.drives[k], fleet.name + ":" + runs[k].ns));
  }
  const bool paced = !s.replay.closed_loop && s.replay.frames_per_s > 0.0;
  StartGate gate(n, s.on_start);
  std::vector<std::thread> threads;
  for (std::size_t k = 0; k < n; ++k) {
    threads.emplace_back([&, k] {
      VehicleRun& run = runs[k];
      bool matched = true;
      try {
        links[k]->waitForService(s.discovery_timeout);
      } catch (const std::exception& e) {
        run.error = e.what();
        matched = false;
      }
      const auto start = gate.arriveAndWait();
      if (!matched) return;
      if (paced && (s.stagger || s.join_s > 0.0)) {
        const double share = static_cast<double>(k) / static_cast<double>(n);
        const double offset_s = (s.stagger ? share / s.replay.frames_per_s : 0.0) + share * s.join_s;
        std::this_thread::sleep_until(start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                  std::chrono::duration<double>(offset_s)));
      }
      try {
        Replayer replayer(*links[k], inputs[k]);
        run.replay = replayer.run(s.replay);
        run.poses = receivedTrajectory(links[k]->poses());
      } catch (const std::exception& e) {
        run.error = e.what();
      }
    });
  }
  for (auto& t : threads) t.join();
  links.clear();  // before the participant
  return runs;
}

FleetRunSummary summarizeFleetRun(const std::vector<VehicleRun>& runs, std::size_t warmup_frames) {
  FleetRunSummary sum;
  sum.vehicles = runs.size();
  for (const auto& r : runs) {
    if (!r.error.empty()) ++sum.failed;
    sum.frames_sent += r.replay.frames_sent;
    sum.poses_received += std::min(r.replay.poses_received, r.replay.frames_sent);
    sum.dropped_by_service += r.replay.dropped_by_service;
    sum.timed_out += r.replay.timed_out;
    sum.write_failures += r.replay.write_failures;
    sum.latency_ms.insert(sum.latency_ms.end(), r.replay.latency_ms.begin(), r.replay.latency_ms.end());
    const auto& keys = r.replay.frame_keys;
    const std::unordered_set<std::int64_t> warmup(keys.begin(), keys.begin() + static_cast<std::ptrdiff_t>(
                                                                               std::min(warmup_frames, keys.size())));
    for (std::size_t i = 0; i < r.replay.latency_ms.size(); ++i) {
      if (warmup.count(r.replay.latency_keys[i]) == 0) sum.steady_latency_ms.push_back(r.replay.latency_ms[i]);
    }
  }
  return sum;
}

}  // namespace lanegeo::cli
