// `lanegeo bench fleet`'s failover part: two --fleet shards on this host, a few vehicles
// at 10 Hz, and a kill -9 of one shard every 6 s (shard-0, shard-1, ...), the killed one
// restarted 3 s later (it re-joins and takes its share back). A failover is a vehicle's gap
// in poses (stamps: the replay is paced at them) that begins at a kill: last pose from the
// dead shard -> first pose from the survivor.
#include <signal.h>

#include <filesystem>
#include <cmath>
#include <future>
#include <mutex>
#include <thread>

#include "bench_fleet.hpp"
#include "fleet_vehicles.hpp"

namespace lanegeo::cli {

namespace {

constexpr double kFirstKillS = 6.0;     // after the vehicles' start: tracks settled
constexpr double kKillPeriodS = 6.0;
constexpr double kRestartAfterS = 3.0;  // the dead shard's lease (1 s) and the takeover first
constexpr double kGapS = 0.25;          // 10 Hz poses: a longer gap is an outage
constexpr double kAtKillS = 0.6;        // an outage beginning this close to a kill is its failover

using Clock = std::chrono::steady_clock;

Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

}  // namespace

FailoverFigures runFailover(const BenchFleetOptions& o, const std::string& scenario) {
  FailoverFigures out;
  const double drive_s = kFirstKillS + kKillPeriodS * o.failover_kills + 2.0;
  FleetDriveOptions d;
  d.scenario = scenario;
  d.km = 0.036 * drive_s + 0.1;
  const FleetDrives fleet = simulateFleetDrives(d, o.failover_vehicles);
  const std::string map = o.work_dir + "/failover/map.osm";
  std::filesystem::create_directories(std::filesystem::path(map).parent_path());
  writeFleetMap(fleet, map);
  std::vector<std::unique_ptr<ServiceProcess>> shards;
  for (int k = 0; k < 2; ++k) shards.push_back(startService(o, map, k, 2));
  std::promise<void> started;
  FleetRunSettings settings;
  settings.replay.frames_per_s = 10.0;
  settings.replay.max_frames = static_cast<std::size_t>(drive_s * 10.0);
  settings.discovery_timeout = std::chrono::milliseconds(60000);
  std::once_flag once;
  auto signal = [&] { std::call_once(once, [&] { started.set_value(); }); };
  settings.on_start = signal;
  std::vector<VehicleRun> runs;
  std::exception_ptr error;
  std::thread vehicles([&] {
    try {
      runs = runFleetVehicles(o.dds, fleet, settings);
    } catch (...) {
      error = std::current_exception();
    }
    signal();  // no start (a DDS error): the kills go ahead against nobody
  });
  started.get_future().wait();
  const auto t0 = Clock::now();
  std::vector<double> kill_s;
  for (int j = 0; j < o.failover_kills; ++j) {
    std::this_thread::sleep_until(t0 + seconds(kFirstKillS + kKillPeriodS * j));
    auto& victim = shards[static_cast<std::size_t>(j % 2)];
    kill_s.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    ::kill(victim->pid(), SIGKILL);
    victim->stop(std::chrono::milliseconds(2000));  // reaps it
    std::this_thread::sleep_until(t0 + seconds(kFirstKillS + kKillPeriodS * j + kRestartAfterS));
    victim = startService(o, map, j % 2, 2);
  }
  vehicles.join();
  for (auto& s : shards) s->stop();
  if (error) std::rethrow_exception(error);
  out.kills = kill_s.size();
  for (std::size_t v = 0; v < runs.size(); ++v) {
    const auto& poses = runs[v].poses;
    const double first = fleet.drives[v]->detections.front().stamp;
    for (std::size_t i = 1; i < poses.size(); ++i) {
      const double gap = poses[i].stamp - poses[i - 1].stamp;
      if (gap <= kGapS) continue;
      const double begins = poses[i - 1].stamp - first;  // s after the vehicle's first frame
      bool at_kill = false;
      for (const double k : kill_s) at_kill = at_kill || std::abs(begins - k) <= kAtKillS;
      if (at_kill) out.gaps_s.push_back(gap);
      else ++out.unmatched_gaps;
    }
  }
  return out;
}

}  // namespace lanegeo::cli
