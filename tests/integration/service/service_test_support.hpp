// Shared by the lanegeo-service integration tests and the Cyclone DDS interop test: child
// processes (fork/exec, stopped by PID), temporary directories, service config files, and
// a DDS reader of the service's /diagnostics key-values. Everything bounded in time.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lanegeo/core/se2.hpp"

namespace diagnostic_msgs::msg {
class DiagnosticArray;
}

namespace lanegeo::test {

/// build/bin (the directory of the running test executable).
std::string binDir();
/// The source tree (LANEGEO_SOURCE_DIR).
std::string sourceDir();
/// config/fastdds/loopback.xml of the source tree.
std::string loopbackProfile();
/// A DDS domain of this test process's own (100..199), as tests/integration/dds does.
std::uint32_t serviceTestDomain();
/// `guard` times LANEGEO_TEST_TIME_SCALE (1..20; unset: 1), which CTest sets in sanitizer
/// builds (LANEGEO_TEST_TIMEOUT_SCALE, cmake/LanegeoTesting.cmake). Only for hang guards:
/// a child's SIGTERM grace, the service's start-up wait, a command's timeout, the wait for
/// a pose whose arrival (not its latency) a test asserts; never for what a test asserts
/// about time.
std::chrono::milliseconds scaledGuard(std::chrono::milliseconds guard);

/// A fresh directory under $TMPDIR (or /tmp), removed with its contents at destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  std::string operator/(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

/// A child process with stdout and stderr redirected to files; the destructor stops it
/// (SIGTERM, then SIGKILL after 5 s) if it still runs.
class ChildProcess {
 public:
  ChildProcess(const std::vector<std::string>& argv, const std::string& stdout_path,
               const std::string& stderr_path,
               const std::vector<std::pair<std::string, std::string>>& env = {});
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  bool running();
  /// Waits for the exit up to `timeout`: the exit code (128 + signal), nullopt if still running.
  std::optional<int> wait(std::chrono::milliseconds timeout);
  /// SIGTERM, waits up to `grace`; SIGKILL after it (then returns nullopt).
  std::optional<int> terminate(std::chrono::milliseconds grace = std::chrono::seconds(10));
  std::string readStdout() const;
  std::string readStderr() const;

 private:
  pid_t pid_ = -1;
  std::optional<int> exit_code_;
  std::string stdout_path_, stderr_path_;
};

struct CommandResult {
  int exit_code = -1;  // -1: killed at the timeout
  std::string out;
  std::string err;
};
/// Runs a command to its end (killed after `timeout`), in `work_dir`'s files for output.
CommandResult runCommand(const std::vector<std::string>& argv, const std::string& work_dir,
                         std::chrono::seconds timeout = std::chrono::seconds(120),
                         const std::vector<std::pair<std::string, std::string>>& env = {});

/// The service's config file (its maps section, service.seed, the diagnostics period).
struct ServiceConfigSpec {
  std::string startup_map;                 // empty: none
  std::vector<std::string> allowed_dirs;   // maps.allowed_dirs
  double max_file_mb = 64.0;
  std::string projection = "local";        // local | utm
  double origin_lat = 49.0, origin_lon = 8.4;
  double diagnostics_period_s = 0.2;
  std::string extra_service_yaml;          // more lines under `service:` (indented 2)
};
void writeServiceConfig(const std::string& path, const ServiceConfigSpec& spec);

/// build/bin/lanegeo-service on the loopback profile (or `profile`) and the test domain,
/// started and waited for (its "running" line, at most 20 s).
class ServiceUnderTest {
 public:
  /// `extra_args` are appended to the command line (--remap ...); `profile` "" = loopback,
  /// unless a `--dds-profile` among `extra_args` gives one (the secure one).
  ServiceUnderTest(const std::string& config_path, const std::string& work_dir,
                   std::uint32_t domain = serviceTestDomain(), const std::vector<std::string>& extra_args = {},
                   const std::string& profile = "");
  bool started() const { return started_; }
  ChildProcess& process() { return process_; }
  std::string log() const { return process_.readStderr(); }

 private:
  ChildProcess process_;
  bool started_ = false;
};

/// The key-values of the next /diagnostics sample (reliable reader, at most `timeout`);
/// empty when none arrived.
std::map<std::string, std::string> readDiagnostics(
    std::uint32_t domain, std::chrono::milliseconds timeout = std::chrono::seconds(5));
/// Waits (at most `timeout`) until `predicate(diagnostics)` holds; the last sample read.
template <class Predicate>
std::map<std::string, std::string> waitForDiagnostics(std::uint32_t domain, Predicate predicate,
                                                      std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::map<std::string, std::string> last;
  while (std::chrono::steady_clock::now() < deadline) {
    last = readDiagnostics(domain, std::chrono::seconds(3));
    if (!last.empty() && predicate(last)) return last;
  }
  return last;
}
/// One reliable /diagnostics reader for a whole test (readDiagnostics makes a participant
/// per call, whose discovery can take seconds on a loaded host): `waitFor` takes the samples
/// as they come until `predicate` holds (at most `timeout`) and returns that sample, else
/// the last one read (empty when none).
/// The statuses of one /diagnostics sample apart, by hardware_id (a fleet's "lanegeo/car1"
/// per vehicle, "lanegeo" for the fleet summary): each status's key-values.
using DiagnosticsByHardware = std::map<std::string, std::map<std::string, std::string>>;
class DiagnosticsMonitor {
 public:
  /// `profile` "" = loopbackProfile().
  explicit DiagnosticsMonitor(std::uint32_t domain, const std::string& profile = "");
  ~DiagnosticsMonitor();
  DiagnosticsMonitor(const DiagnosticsMonitor&) = delete;
  DiagnosticsMonitor& operator=(const DiagnosticsMonitor&) = delete;
  std::map<std::string, std::string> waitFor(
      const std::function<bool(const std::map<std::string, std::string>&)>& predicate,
      std::chrono::milliseconds timeout);
  /// waitFor with each status apart (a fleet's per-vehicle counters).
  DiagnosticsByHardware waitForEach(const std::function<bool(const DiagnosticsByHardware&)>& predicate,
                                    std::chrono::milliseconds timeout);

 private:
  /// Takes samples until `done` holds for one (true) or `timeout` has passed (false).
  bool takeUntil(const std::function<bool(const diagnostic_msgs::msg::DiagnosticArray&)>& done,
                 std::chrono::milliseconds timeout);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A counter of the diagnostics (0 when absent).
std::uint64_t counter(const std::map<std::string, std::string>& diagnostics, const std::string& key);

/// Appends a `localizer:` section that turns the method's wall-clock safety nets off
/// (dcsac.time_budget_ms, graph.max_solver_time_s): a test comparing the service with
/// `lanegeo run --config` on this file then does not depend on the machine's load.
void appendNoTimeBudgets(const std::string& config_path);

/// `lanegeo sim SCENARIO --seed SEED --out DIR` (a dataset directory with map.osm).
void simulateDataset(const std::string& scenario, std::uint64_t seed, const std::string& dir);

/// A fleet's drives: the rural scenario (seed 3) as `tmp`/base, then `vehicles` distinct
/// drives of `km` over its map (seeds 1..vehicles) as `tmp`/car1, car2, ...; every dataset
/// carries the same map. Returns the datasets' directories. Throws when `lanegeo sim` fails.
std::vector<std::string> simulateFleetDatasets(const TempDir& tmp, int vehicles, double km);

/// `lanegeo replay` of each of `datasets` as vehicle car1, car2, ... (one child process each,
/// poses recorded to `tmp`/carK.tum, output to carK.out / carK.err), on `profile` ("" = loopback).
struct FleetReplays {
  std::string rate = "1";  // --rate: 1 = real time, max = closed loop
  int frames = 0;          // --max-frames
  int timeout_ms = 3000, discovery_timeout_ms = 20000;
  std::string profile;
  std::string reliability = "best_effort";  // --reliability of the input writers
};
std::vector<std::unique_ptr<ChildProcess>> startFleetReplays(const TempDir& tmp, const std::vector<std::string>& datasets,
                                                             std::uint32_t domain, const FleetReplays& o);
/// The `service:` lines of a --fleet shard of the fleet tests (one worker, vehicles carN,
/// lease 1 s, snapshots 1 Hz).
std::string fleetShardYaml(const std::string& shard_id);

/// simulateDataset into `tmp`/ds, and `tmp`/lanegeo.yaml: a service config with that
/// dataset's map as start-up map, `tmp` as the allowed dir and `extra_service_yaml` under
/// `service:` (ServiceConfigSpec). Returns the dataset dir.
std::string simulateServedDataset(const TempDir& tmp, const std::string& scenario,
                                  std::uint64_t seed, const std::string& extra_service_yaml = "");

/// Largest position difference (m) between two trajectories over their common stamps
/// (matched to 1 us); `matched` receives the number of common stamps.
double maxPositionDifference(const std::vector<core::StampedPose>& a,
                             const std::vector<core::StampedPose>& b, std::size_t* matched);

}  // namespace lanegeo::test
