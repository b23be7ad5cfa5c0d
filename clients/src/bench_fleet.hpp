// What `lanegeo bench fleet` (cmd_bench_fleet.cpp) shares with its failover part
// (bench_fleet_failover.cpp): the options and the service processes it starts.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "dds_client.hpp"
#include "dds_service_process.hpp"

namespace lanegeo::cli {

struct BenchFleetOptions {
  std::vector<std::string> drives = {"town-rural-hd", "motorway-hd"};
  std::vector<std::size_t> steps = {8, 12, 16, 20, 24, 32, 48, 64, 96, 128};
  std::vector<int> shard_counts = {1, 2};
  double step_s = 15.0;         // driving time per step
  double rate_hz = 10.0;
  double p99_limit_ms = 50.0;
  double warmup_s = 3.0;        // each vehicle's first seconds: out of the steady p99
  double join_s = 0.0;          // vehicle k of N joins k/N of this after the first (0: at once)
  std::size_t baseline_vehicles = 4;
  int failover_kills = 10;      // kill -9 of a shard, alternately, each restarted (0: none)
  std::size_t failover_vehicles = 6;
  double budget_s = 540.0;      // no new step after this
  std::string service;          // lanegeo-service (default: beside this executable)
  std::string work_dir;         // configs and maps (default: a new directory under /tmp)
  DdsClientOptions dds;
};

/// lanegeo-service beside this executable.
std::string siblingService();

/// Starts service `index` on `map` (local metres): a --fleet shard "shard-<index>" of
/// `shards` on this host (workers: the cores / shards), or with `shards` 0 a single-vehicle
/// service under namespace car<index>. Logs to <work dir>/services.log.
std::unique_ptr<ServiceProcess> startService(const BenchFleetOptions& o, const std::string& map, int index, int shards);

struct FailoverFigures {
  std::size_t kills = 0;
  std::vector<double> gaps_s;  // per vehicle and kill: last pose before it -> first pose after (s)
  std::size_t unmatched_gaps = 0;  // pose gaps > 0.25 s not at a kill (a re-join's handover, a slow frame)
};

/// Two shards, `failover_vehicles` vehicles of `scenario` at 10 Hz, `failover_kills` kills
/// (shard-0, shard-1, ... each restarted 3 s after its kill, 6 s apart).
FailoverFigures runFailover(const BenchFleetOptions& o, const std::string& scenario);

}  // namespace lanegeo::cli
