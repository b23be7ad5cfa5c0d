// `lanegeo bench fleet`: how many vehicles at 10 Hz one host sustains (zero drops,
// end-to-end p99 <= 50 ms), with one fleet shard and with two, on a town-rural and a
// multi-lane drive; memory per vehicle (RSS growth / vehicles; the map is loaded once per
// process); and the baseline, one single-vehicle lanegeo-service per vehicle. Every step
// starts fresh service processes (loopback profile), ramps the vehicles of one
// `fleet-sim`-style process (fleet_vehicles.hpp) and stops at the first step not sustained.
// Not a test: the figures depend on the machine and its load (printed).
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

#include "commands.hpp"
#include "dds_percentiles.hpp"
#include "bench_fleet.hpp"
#include "fleet_status_reader.hpp"
#include "fleet_vehicles.hpp"
#include "process_usage.hpp"

namespace lanegeo::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct StepResult {
  std::size_t vehicles = 0;
  FleetRunSummary run;
  LatencySummary latency;         // every frame
  LatencySummary steady;          // after each vehicle's warm-up
  double service_p99_ms = 0.0;    // the worst period's receipt -> pose p99 (lanegeo/fleet/status)
  double processing_p99_ms = 0.0; // the worst period's method p99
  std::uint64_t service_drops = 0;  // lanegeo/fleet/status, every reason
  std::string drop_reasons;         // the non-zero ones, "queue_overflow 12, ..."
  double rss_idle_mib = 0.0, rss_mib = 0.0, cpu_s = 0.0, wall_s = 0.0;
  bool sustained = false;
};

StepResult runStep(const BenchFleetOptions& o, const FleetDrives& all, const std::string& map, int shards,
                   std::size_t vehicles, bool baseline) {
  StepResult r;
  r.vehicles = vehicles;
  FleetDrives fleet;
  fleet.name = all.name;
  fleet.drives.assign(all.drives.begin(), all.drives.begin() + static_cast<std::ptrdiff_t>(vehicles));
  std::vector<std::unique_ptr<ServiceProcess>> services;
  for (int k = 0; k < (baseline ? static_cast<int>(vehicles) : shards); ++k)
    services.push_back(startService(o, map, k, baseline ? 0 : shards));
  const auto participant = makeClientParticipant(o.dds, "lanegeo_bench_fleet");
  FleetStatusReader status(*participant);
  // Ready: each shard's first summary (its map is loaded); the single-vehicle services:
  // the vehicles' own discovery wait.
  if (!baseline) {
    status.waitFor([&](const auto& m) { return m.size() >= static_cast<std::size_t>(shards); }, std::chrono::seconds(60));
  } else {
    std::this_thread::sleep_for(std::chrono::seconds(3));
  }
  for (auto& s : services) r.rss_idle_mib += residentMiB(s->pid());
  double cpu0 = 0.0;
  for (auto& s : services) cpu0 += cpuSeconds(s->pid());
  FleetRunSettings settings;
  settings.replay.frames_per_s = o.rate_hz;
  settings.replay.max_frames = static_cast<std::size_t>(o.step_s * o.rate_hz);
  settings.discovery_timeout = std::chrono::milliseconds(60000);
  settings.join_s = o.join_s;
  const std::size_t history_before = status.history().size();
  const auto start = Clock::now();
  const auto runs = runFleetVehicles(o.dds, fleet, settings);
  r.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  for (auto& s : services) {
    r.rss_mib += residentMiB(s->pid());
    r.cpu_s += cpuSeconds(s->pid());
  }
  r.cpu_s -= cpu0;
  if (!baseline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1200));  // the last period's summary
    const auto history = status.history();
    for (std::size_t k = history_before; k < history.size(); ++k) {
      r.service_p99_ms = std::max(r.service_p99_ms, history[k].latency_p99_ms());
      r.processing_p99_ms = std::max(r.processing_p99_ms, history[k].processing_p99_ms());
    }
    std::map<std::string, std::uint64_t> reasons;
    for (const auto& [id, m] : status.latest()) {
      reasons["queue_overflow"] += m.dropped_queue_overflow();
      reasons["no_odometry"] += m.dropped_no_odometry();
      reasons["odometry_not_covered"] += m.dropped_odometry_not_covered();
      reasons["odometry_too_old"] += m.dropped_odometry_too_old();
      reasons["odometry_gap"] += m.dropped_odometry_gap();
      reasons["invalid_stamp"] += m.dropped_invalid_stamp();
      reasons["out_of_order"] += m.dropped_out_of_order();
      reasons["invalid_prior"] += m.dropped_invalid_prior();
      reasons["internal_error"] += m.dropped_internal_error();
    }
    for (const auto& [reason, n] : reasons) {
      r.service_drops += n;
      if (n > 0) r.drop_reasons += (r.drop_reasons.empty() ? "" : ", ") + reason + " " + std::to_string(n);
    }
  }
  for (auto& s : services) s->stop();
  r.run = summarizeFleetRun(runs, static_cast<std::size_t>(o.warmup_s * o.rate_hz));
  r.latency = summarizeLatency(r.run.latency_ms);
  r.steady = summarizeLatency(r.run.steady_latency_ms);
  r.sustained = r.run.failed == 0 && r.run.lost() == 0 && r.service_drops == 0 && r.run.frames_sent > 0 &&
                r.steady.p99_ms <= o.p99_limit_ms;
  return r;
}

void printStep(const std::string& label, const StepResult& r) {
  const double n = static_cast<double>(r.vehicles);
  std::cout << std::fixed << std::setprecision(1) << std::left << std::setw(22) << label << std::right
            << std::setw(5) << r.vehicles << std::setw(7) << r.run.frames_sent << std::setw(6)
            << r.run.lost() + r.service_drops << std::setw(8) << r.latency.p50_ms << std::setw(8)
            << r.latency.p99_ms << std::setw(8) << r.steady.p99_ms << std::setw(8) << r.service_p99_ms
            << std::setw(8) << r.processing_p99_ms << std::setw(8) << 100.0 * r.cpu_s / std::max(r.wall_s, 1e-9) << std::setw(9)
            << r.rss_idle_mib << std::setw(9) << r.rss_mib << std::setprecision(2) << std::setw(8)
            << (r.rss_mib - r.rss_idle_mib) / n << "  " << (r.sustained ? "yes" : "no") << "   load "
            << loadAverage() << "\n";
  if (r.run.lost() > 0 || r.service_drops > 0) {
    std::cout << "    lost: " << r.run.lost() << " frames without a pose at the vehicles (" << r.run.timed_out
              << " timed out, " << r.run.write_failures << " write failures); the service dropped "
              << r.service_drops << (r.drop_reasons.empty() ? "" : " (" + r.drop_reasons + ")") << "\n";
  }
  std::cout << std::flush;
}

void printHeader() {
  std::cout << std::left << std::setw(22) << "step" << std::right << std::setw(5) << "veh" << std::setw(7) << "frames"
            << std::setw(6) << "lost" << std::setw(8) << "p50" << std::setw(8) << "p99" << std::setw(8) << "p99 st"
            << std::setw(8) << "svc p99" << std::setw(8) << "alg p99" << std::setw(8) << "CPU %"
            << std::setw(9) << "idle MiB" << std::setw(9) << "RSS MiB" << std::setw(8) << "MiB/veh" << "  sustained\n";
}

int runBenchFleet(BenchFleetOptions o) {
  if (o.service.empty()) o.service = siblingService();
  if (o.work_dir.empty()) o.work_dir = (fs::temp_directory_path() / ("lanegeo-bench-fleet-" + std::to_string(getpid()))).string();
  fs::create_directories(o.work_dir);
  const auto t0 = Clock::now();
  auto over_budget = [&] { return std::chrono::duration<double>(Clock::now() - t0).count() > o.budget_s; };
  std::cout << "bench fleet: " << o.rate_hz << " Hz per vehicle, " << o.step_s << " s per step, ";
  if (o.join_s > 0.0)
    std::cout << "vehicles joining over " << o.join_s << " s, ";
  else
    std::cout << "all vehicles at once, ";
  std::cout << "sustained = zero drops and "
            << "end-to-end p99 <= " << o.p99_limit_ms << " ms; " << std::thread::hardware_concurrency()
            << " cores, load " << loadAverage() << "; latencies in ms (p99 st: after each vehicle's first " << o.warmup_s
            << " s; svc: receipt -> pose in the service, alg: the method, worst period of lanegeo/fleet/status)" << " (shared machine: other processes take CPU too; the vehicles' "
            << "process runs on the same host)\n";
  std::vector<std::string> summary;
  for (const auto& name : o.drives) {
    FleetDriveOptions d;
    d.scenario = name;
    d.km = 0.036 * o.step_s + 0.1;
    const std::size_t max_vehicles = std::max(o.steps.back(), o.baseline_vehicles);
    const FleetDrives fleet = simulateFleetDrives(d, max_vehicles);
    const std::string map = o.work_dir + "/" + name + "/map.osm";
    fs::create_directories(fs::path(map).parent_path());
    writeFleetMap(fleet, map);
    std::cout << "\n" << name << ": " << max_vehicles << " drives simulated\n";
    printHeader();
    for (const int shards : o.shard_counts) {
      std::size_t best = 0;
      StepResult best_step;
      for (const std::size_t n : o.steps) {
        if (over_budget()) break;
        const StepResult r = runStep(o, fleet, map, shards, n, false);
        printStep(name + " " + std::to_string(shards) + " shard" + (shards > 1 ? "s" : ""), r);
        if (!r.sustained) break;
        best = n;
        best_step = r;
      }
      std::ostringstream line;
      line << std::fixed << std::setprecision(2) << name << ", " << shards << " shard(s): " << best
           << " vehicles sustained";
      if (best > 0)
        line << " (p99 " << best_step.steady.p99_ms << " ms after warm-up, " << best_step.latency.p99_ms << " ms all, " << (best_step.rss_mib - best_step.rss_idle_mib) / static_cast<double>(best)
             << " MiB per vehicle over " << best_step.rss_idle_mib << " MiB idle, "
             << best_step.cpu_s / best_step.wall_s / static_cast<double>(best) * 100.0 << " % of a core per vehicle, "
             << static_cast<double>(shards) / static_cast<double>(best) << " service participants per vehicle)";
      summary.push_back(line.str());
    }
    if (o.baseline_vehicles > 0 && name == o.drives.front() && !over_budget()) {
      const StepResult r = runStep(o, fleet, map, 0, o.baseline_vehicles, true);
      printStep(name + " single-vehicle", r);
      const double n = static_cast<double>(r.vehicles);
      std::ostringstream line;
      line << std::fixed << std::setprecision(2) << name << ", baseline: " << r.vehicles
           << " single-vehicle services, " << (r.sustained ? "sustained" : "NOT sustained") << " (p99 "
           << r.steady.p99_ms << " ms after warm-up, " << r.latency.p99_ms << " ms all), " << r.rss_mib / n << " MiB per vehicle, " << r.cpu_s / r.wall_s / n * 100.0
           << " % of a core per vehicle, 1 service participant per vehicle";
      summary.push_back(line.str());
    }
  }
  if (o.failover_kills > 0 && !o.drives.empty() && !over_budget()) {
    std::cout << "\nfailover: 2 shards, " << o.failover_vehicles << " vehicles of " << o.drives.front() << ", "
              << o.failover_kills << " kills -9 (load " << loadAverage() << ")\n" << std::flush;
    const FailoverFigures f = runFailover(o, o.drives.front());
    std::vector<double> gaps = f.gaps_s;
    std::sort(gaps.begin(), gaps.end());
    std::ostringstream line;
    line << std::fixed << std::setprecision(2) << "failover (last pose of the dead shard -> first of the survivor): "
         << gaps.size() << " vehicle outages over " << f.kills << " kills";
    if (!gaps.empty()) line << ", p50 " << nearestRank(gaps, 50) << " s, max " << gaps.back() << " s";
    line << " (" << f.unmatched_gaps << " other gaps > 0.25 s)";
    std::cout << line.str() << "\n";
    summary.push_back(line.str());
  }
  std::cout << "\nsummary (load " << loadAverage() << ", " << std::setprecision(0)
            << std::chrono::duration<double>(Clock::now() - t0).count() << " s):\n";
  for (const auto& s : summary) std::cout << "  " << s << "\n";
  return 0;
}

}  // namespace

void addBenchFleetCommand(CLI::App& app) {
  CLI::App* bench = benchGroup(app);
  auto o = std::make_shared<BenchFleetOptions>();
  o->dds.domain_id = 150 + static_cast<std::uint32_t>(getpid() % 80);  // not another run's
  auto* cmd = bench->add_subcommand(
      "fleet", "Vehicles one host sustains with lanegeo-service --fleet (1 and 2 shards) and the single-vehicle baseline");
  cmd->add_option("--drives", o->drives, "-hd scenarios to drive")->delimiter(',')->capture_default_str();
  cmd->add_option("--steps", o->steps, "Vehicle counts of the ramp")->delimiter(',')->capture_default_str();
  cmd->add_option("--shards", o->shard_counts, "Shard counts on this host")->delimiter(',')->capture_default_str();
  cmd->add_option("--step-s", o->step_s, "Seconds of driving per step")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--rate", o->rate_hz, "Frames per second per vehicle")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--p99-ms", o->p99_limit_ms, "End-to-end p99 limit of a sustained step")->capture_default_str();
  cmd->add_option("--warmup-s", o->warmup_s, "Each vehicle's first seconds, left out of the steady p99")
      ->capture_default_str();
  cmd->add_option("--join-s", o->join_s,
                  "Vehicle k of N joins k/N of this many seconds after the first (0: all in the first frame period)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--baseline-vehicles", o->baseline_vehicles, "Single-vehicle services of the baseline (0: none)")
      ->capture_default_str();
  cmd->add_option("--failover-kills", o->failover_kills, "Kills of the failover part (0: none)")->capture_default_str();
  cmd->add_option("--failover-vehicles", o->failover_vehicles, "Vehicles of the failover part")->capture_default_str();
  cmd->add_option("--budget-s", o->budget_s, "No new step after this long")->capture_default_str();
  cmd->add_option("--service", o->service, "lanegeo-service executable (default: beside lanegeo)");
  cmd->add_option("--work-dir", o->work_dir, "Configs and maps (default: a new directory in /tmp)");
  addDdsClientOptions(*cmd, o->dds);
  cmd->callback([o] { throw CliExit{runBenchFleet(*o)}; });
}

}  // namespace lanegeo::cli
