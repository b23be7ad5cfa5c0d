// `lanegeo fleet-sim`: N simulated vehicles from one process against a running
// `lanegeo-service --fleet` (fleet_vehicles.hpp): distinct drives over one map, each under
// its own namespace car0 .. carN-1, through one DDS participant; closed loop or at a fixed
// rate; prints every vehicle's ATE against its ground truth and the end-to-end latency
// distribution (publish detection frame -> receive its pose), optionally records both.
#include <cmath>
#include <stdexcept>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "commands.hpp"
#include "dds_percentiles.hpp"
#include "fleet_vehicles.hpp"
#include "lanegeo/eval/trajectory_errors.hpp"
#include "lanegeo/io/io_error.hpp"
#include "lanegeo/io/tum.hpp"

namespace lanegeo::cli {
namespace {

// Without --km, a --duration run simulates this far per second of it (the fastest lanes
// of the generated networks are below 130 km/h): enough road, and no 7 km drive per vehicle.
constexpr double kKmPerDurationS = 0.036;

struct FleetSimOptions {
  std::size_t vehicles = 0;
  FleetDriveOptions drives;
  bool km_given = false;
  std::string rate = "10";  // Hz, or "max" (closed loop)
  double duration_s = 0.0;  // 0: the whole drive
  std::string record_dir;
  std::string write_map;
  bool no_run = false;
  int timeout_ms = 3000;
  int discovery_timeout_ms = 30000;
  std::string ns_prefix = "car";
  DdsClientOptions dds;
};

FleetRunSettings settingsOf(const FleetSimOptions& o) {
  FleetRunSettings s;
  s.ns_prefix = o.ns_prefix;
  s.discovery_timeout = std::chrono::milliseconds(o.discovery_timeout_ms);
  s.replay.pose_timeout = std::chrono::milliseconds(o.timeout_ms);
  double frames_per_s = 10.0;  // the drives' detection rate: closed loop --duration counts in it
  if (o.rate == "max") {
    s.replay.closed_loop = true;
  } else {
    std::size_t used = 0;
    try {
      frames_per_s = std::stod(o.rate, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != o.rate.size() || !(frames_per_s > 0.0) || !std::isfinite(frames_per_s))
      throw std::invalid_argument("--rate: expected frames per second (10) or 'max', got '" + o.rate + "'");
    s.replay.frames_per_s = frames_per_s;
  }
  if (o.duration_s > 0.0) s.replay.max_frames = static_cast<std::size_t>(std::llround(o.duration_s * frames_per_s));
  return s;
}

void printDistribution(const std::vector<double>& latency_ms) {
  if (latency_ms.empty()) {
    std::cout << "latency: no pose received\n";
    return;
  }
  std::vector<double> ms = latency_ms;
  std::sort(ms.begin(), ms.end());
  std::cout << std::fixed << std::setprecision(2) << "latency (publish -> pose, " << ms.size()
            << " frames): p50 " << nearestRank(ms, 50) << " p90 " << nearestRank(ms, 90) << " p99 "
            << nearestRank(ms, 99) << " p99.9 " << nearestRank(ms, 99.9) << " max " << ms.back() << " ms\n";
  const double edges[] = {5, 10, 20, 50, 100};
  std::size_t below = 0;
  std::cout << "  histogram:";
  for (const double e : edges) {
    const auto n = static_cast<std::size_t>(std::lower_bound(ms.begin(), ms.end(), e) - ms.begin());
    std::cout << " <" << std::setprecision(0) << e << " ms " << (n - below);
    below = n;
  }
  std::cout << " >=100 ms " << (ms.size() - below) << "\n";
}

void record(const std::string& dir, const FleetDrives& fleet, const std::vector<VehicleRun>& runs) {
  std::filesystem::create_directories(dir);
  std::ofstream csv(dir + "/latency.csv");
  csv << "vehicle,stamp_ns,latency_ms\n";
  for (std::size_t k = 0; k < runs.size(); ++k) {
    io::writeTum(dir + "/" + runs[k].ns + ".tum", runs[k].poses);
    io::writeTum(dir + "/" + runs[k].ns + "_groundtruth.tum", fleet.drives[k]->groundtruth);
    const auto& r = runs[k].replay;
    for (std::size_t i = 0; i < r.latency_ms.size(); ++i)
      csv << runs[k].ns << "," << r.latency_keys[i] << "," << r.latency_ms[i] << "\n";
  }
  if (!csv) throw std::runtime_error("cannot write " + dir + "/latency.csv");
}

int runFleetSim(FleetSimOptions o) {
  FleetRunSettings settings;
  FleetDrives fleet;
  try {
    settings = settingsOf(o);
    if (!o.km_given) o.drives.km = o.duration_s > 0.0 ? kKmPerDurationS * o.duration_s : 0.0;
    fleet = simulateFleetDrives(o.drives, o.vehicles);
    if (!o.write_map.empty()) writeFleetMap(fleet, o.write_map);
  } catch (const std::exception& e) {
    std::cerr << "lanegeo fleet-sim: " << e.what() << "\n";
    return 2;
  }
  std::cout << "fleet-sim: " << o.vehicles << " vehicles over " << fleet.name << " (seeds "
            << o.drives.first_seed << ".." << o.drives.first_seed + o.vehicles - 1 << ")"
            << (o.write_map.empty() ? "" : ", map written to " + o.write_map) << "\n";
  if (o.no_run) return 0;
  std::cout << "  " << o.ns_prefix << "0.." << o.ns_prefix << o.vehicles - 1 << " at "
            << (settings.replay.closed_loop ? "max (closed loop)" : o.rate + " Hz") << "\n" << std::flush;
  const std::vector<VehicleRun> runs = runFleetVehicles(o.dds, fleet, settings);
  std::cout << std::left << std::setw(10) << "vehicle" << std::right << std::setw(7) << "frames" << std::setw(7)
            << "poses" << std::setw(7) << "lost" << std::setw(9) << "ATE m" << std::setw(9) << "p50 ms"
            << std::setw(9) << "p99 ms" << "\n";
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const auto& r = runs[k];
    if (!r.error.empty()) {
      std::cout << std::left << std::setw(10) << r.ns << " error: " << r.error << "\n";
      continue;
    }
    const auto lat = summarizeLatency(r.replay.latency_ms);
    const double ate = r.poses.empty() ? std::nan("") : eval::evaluateTrajectory(r.poses, fleet.drives[k]->groundtruth).ate_rmse_m;
    std::cout << std::left << std::setw(10) << r.ns << std::right << std::setw(7) << r.replay.frames_sent
              << std::setw(7) << r.replay.poses_received << std::setw(7)
              << (r.replay.frames_sent - std::min(r.replay.poses_received, r.replay.frames_sent)) << std::fixed
              << std::setprecision(3) << std::setw(9) << ate << std::setprecision(2) << std::setw(9) << lat.p50_ms
              << std::setw(9) << lat.p99_ms << "\n";
  }
  const FleetRunSummary sum = summarizeFleetRun(runs);
  std::cout << "all: " << sum.frames_sent << " frames sent, " << sum.poses_received << " poses, "
            << sum.dropped_by_service << " dropped by the service, " << sum.timed_out << " timed out, "
            << sum.write_failures << " write failures, " << sum.failed << " vehicles failed\n";
  printDistribution(sum.latency_ms);
  if (!o.record_dir.empty()) {
    try {
      record(o.record_dir, fleet, runs);
      std::cout << "recorded poses, ground truth and latencies in " << o.record_dir << "\n";
    } catch (const std::exception& e) {
      std::cerr << "lanegeo fleet-sim: " << e.what() << "\n";
      return 1;
    }
  }
  return sum.failed > 0 || (sum.frames_sent > 0 && sum.poses_received == 0) ? 1 : 0;
}

}  // namespace

void addFleetSimCommand(CLI::App& app) {
  auto o = std::make_shared<FleetSimOptions>();
  auto* cmd = app.add_subcommand(
      "fleet-sim", "N simulated vehicles from one process against a running lanegeo-service --fleet");
  cmd->add_option("--vehicles", o->vehicles, "Number of vehicles (namespaces car0 .. carN-1)")
      ->required()
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--scenario", o->drives.scenario,
                  "A generated drive of the -hd style (town-rural-hd, motorway-hd, ...; one map for all)");
  addMapDriveOptions(*cmd, o->drives.map);
  cmd->add_option("--map-seed", o->drives.map_seed, "--scenario: the seed of its map")->capture_default_str();
  cmd->add_option("--first-seed", o->drives.first_seed, "Vehicle k drives with seed FIRST+k")->capture_default_str();
  cmd->add_option("--rate", o->rate, "Frames per second per vehicle, or 'max' (closed loop)")->capture_default_str();
  cmd->add_option("--duration", o->duration_s, "Seconds of each drive (at --rate; default: all of it)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--record", o->record_dir,
                  "Write <vehicle>.tum, <vehicle>_groundtruth.tum and latency.csv here");
  cmd->add_option("--write-map", o->write_map, "Write the drives' map (OSM, local metres) for the service");
  cmd->add_flag("--no-run", o->no_run, "Only simulate (and --write-map)");
  cmd->add_option("--ns-prefix", o->ns_prefix, "Vehicle namespaces are PREFIX0 .. PREFIXN-1")->capture_default_str();
  cmd->add_option("--timeout-ms", o->timeout_ms, "Wait per frame (max) / after the last frame (paced)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--discovery-timeout-ms", o->discovery_timeout_ms, "Wait for the service's endpoints")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  addDdsClientOptions(*cmd, o->dds);
  cmd->callback([o, cmd] {
    o->km_given = cmd->count("--km") > 0;
    if (o->km_given) o->drives.km = o->drives.map.length_km;
    throw CliExit{runFleetSim(*o)};
  });
}

}  // namespace lanegeo::cli
