#include "service_test_support.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace lanegeo::test {

namespace fs = std::filesystem;

std::string binDir() { return fs::read_symlink("/proc/self/exe").parent_path().string(); }

std::string sourceDir() {
  const char* s = std::getenv("LANEGEO_SOURCE_DIR");
  if (s == nullptr) throw std::runtime_error("LANEGEO_SOURCE_DIR is not set (run through ctest)");
  return s;
}

std::string loopbackProfile() { return sourceDir() + "/config/fastdds/loopback.xml"; }

std::uint32_t serviceTestDomain() { return 100U + static_cast<std::uint32_t>(getpid()) % 100U; }

std::chrono::milliseconds scaledGuard(std::chrono::milliseconds guard) {
  const char* s = std::getenv("LANEGEO_TEST_TIME_SCALE");
  const double scale = s != nullptr ? std::clamp(std::atof(s), 1.0, 20.0) : 1.0;
  return std::chrono::milliseconds(static_cast<std::int64_t>(static_cast<double>(guard.count()) * scale));
}

TempDir::TempDir() {
  const char* base = std::getenv("TMPDIR");
  std::string templ = std::string(base != nullptr ? base : "/tmp") + "/lanegeo-test-XXXXXX";
  if (mkdtemp(templ.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  path_ = templ;
}

TempDir::~TempDir() {
  // LANEGEO_KEEP_TEST_DIR=1 keeps the directory (logs, datasets, recorded poses) to debug a run.
  const char* keep = std::getenv("LANEGEO_KEEP_TEST_DIR");
  if (keep != nullptr && std::string(keep) == "1") {
    std::cerr << "kept test directory " << path_ << "\n";
    return;
  }
  std::error_code ec;
  fs::remove_all(path_, ec);
}

namespace {
int exitCodeOf(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}
std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const std::string& stdout_path,
                           const std::string& stderr_path,
                           const std::vector<std::pair<std::string, std::string>>& env)
    : stdout_path_(stdout_path), stderr_path_(stderr_path) {
  // Everything the child needs is built before fork (the parent has DDS threads).
  std::vector<std::string> args = argv;
  std::vector<char*> cargv;
  for (auto& a : args) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  std::vector<std::string> envs;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry(*e);
    bool overridden = false;
    for (const auto& [k, v] : env) overridden |= entry.rfind(k + "=", 0) == 0;
    if (!overridden) envs.push_back(entry);
  }
  for (const auto& [k, v] : env) envs.push_back(k + "=" + v);
  std::vector<char*> cenv;
  for (auto& e : envs) cenv.push_back(e.data());
  cenv.push_back(nullptr);
  const int out = open(stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int err = open(stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (out < 0 || err < 0) throw std::runtime_error("cannot create " + stdout_path);
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    dup2(out, 1);
    dup2(err, 2);
    execve(cargv[0], cargv.data(), cenv.data());
    _exit(127);
  }
  close(out);
  close(err);
}

ChildProcess::~ChildProcess() {
  if (running()) terminate(std::chrono::seconds(5));
}

bool ChildProcess::running() {
  if (pid_ <= 0 || exit_code_) return false;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) == pid_) {
    exit_code_ = exitCodeOf(status);
    return false;
  }
  return true;
}

std::optional<int> ChildProcess::wait(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (running() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return exit_code_;
}

std::optional<int> ChildProcess::terminate(std::chrono::milliseconds grace) {
  if (!running()) return exit_code_;
  kill(pid_, SIGTERM);
  if (wait(scaledGuard(grace))) return exit_code_;
  kill(pid_, SIGKILL);
  int status = 0;
  waitpid(pid_, &status, 0);
  exit_code_ = exitCodeOf(status);
  return std::nullopt;
}

std::string ChildProcess::readStdout() const { return slurp(stdout_path_); }
std::string ChildProcess::readStderr() const { return slurp(stderr_path_); }

CommandResult runCommand(const std::vector<std::string>& argv, const std::string& work_dir,
                         std::chrono::seconds timeout,
                         const std::vector<std::pair<std::string, std::string>>& env) {
  static int counter = 0;
  const std::string stem = work_dir + "/cmd" + std::to_string(++counter);
  ChildProcess p(argv, stem + ".out", stem + ".err", env);
  CommandResult r;
  const auto code = p.wait(scaledGuard(timeout));
  if (code) {
    r.exit_code = *code;
  } else {
    p.terminate(std::chrono::seconds(2));
  }
  r.out = p.readStdout();
  r.err = p.readStderr();
  return r;
}

void writeServiceConfig(const std::string& path, const ServiceConfigSpec& s) {
  std::ofstream f(path);
  f << "service:\n  seed: 1\n  diagnostics_period_s: " << s.diagnostics_period_s << "\n"
    << s.extra_service_yaml << "maps:\n  max_file_mb: " << s.max_file_mb << "\n";
  if (!s.startup_map.empty()) f << "  startup: \"" << s.startup_map << "\"\n";
  f << "  allowed_dirs:\n";
  for (const auto& d : s.allowed_dirs) f << "    - \"" << d << "\"\n";
  f << "  projection:\n    type: " << s.projection << "\n    origin:\n      lat: " << s.origin_lat
    << "\n      lon: " << s.origin_lon << "\n";
  if (!f) throw std::runtime_error("cannot write " + path);
}

namespace {
std::vector<std::string> serviceCommand(const std::string& config_path, std::uint32_t domain,
                                        const std::vector<std::string>& extra_args, const std::string& profile) {
  std::vector<std::string> argv = {binDir() + "/lanegeo-service", "--config", config_path, "--domain",
                                   std::to_string(domain)};
  // The loopback profile unless the test gives its own (`profile`, or the secure one in
  // `extra_args`).
  if (!profile.empty()) {
    argv.insert(argv.end(), {"--dds-profile", profile});
  } else if (std::find(extra_args.begin(), extra_args.end(), "--dds-profile") == extra_args.end()) {
    argv.insert(argv.end(), {"--dds-profile", loopbackProfile()});
  }
  argv.insert(argv.end(), extra_args.begin(), extra_args.end());
  return argv;
}
}  // namespace

ServiceUnderTest::ServiceUnderTest(const std::string& config_path, const std::string& work_dir,
                                   std::uint32_t domain, const std::vector<std::string>& extra_args,
                                   const std::string& profile)
    : process_(serviceCommand(config_path, domain, extra_args, profile), work_dir + "/service.out",
               work_dir + "/service.err") {
  const auto deadline = std::chrono::steady_clock::now() + scaledGuard(std::chrono::seconds(20));
  while (std::chrono::steady_clock::now() < deadline && process_.running()) {
    if (log().find("lanegeo-service: running") != std::string::npos) {
      started_ = true;
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

void appendNoTimeBudgets(const std::string& config_path) {
  std::ofstream(config_path, std::ios::app)
      << "localizer:\n  dcsac:\n    time_budget_ms: 1000000\n  graph:\n    max_solver_time_s: 1000\n";
}

void simulateDataset(const std::string& scenario, std::uint64_t seed, const std::string& dir) {
  const auto r = runCommand({binDir() + "/lanegeo", "sim", scenario, "--seed", std::to_string(seed),
                             "--out", dir},
                            fs::path(dir).parent_path().string());
  if (r.exit_code != 0) throw std::runtime_error("lanegeo sim failed: " + r.err);
}

std::vector<std::string> simulateFleetDatasets(const TempDir& tmp, int vehicles, double km) {
  simulateDataset("rural", 3, tmp / "base");
  std::vector<std::string> datasets;
  for (int k = 1; k <= vehicles; ++k) {
    const std::string ds = tmp / ("car" + std::to_string(k));
    const auto r = runCommand({binDir() + "/lanegeo", "sim", "--map", tmp / "base/map.osm", "--km",
                               std::to_string(km), "--seed", std::to_string(k), "--out", ds},
                              tmp.path(), std::chrono::seconds(60));
    if (r.exit_code != 0) throw std::runtime_error("lanegeo sim failed: " + r.out + r.err);
    datasets.push_back(ds);
  }
  return datasets;
}

std::vector<std::unique_ptr<ChildProcess>> startFleetReplays(const TempDir& tmp, const std::vector<std::string>& datasets,
                                                             std::uint32_t domain, const FleetReplays& o) {
  std::vector<std::unique_ptr<ChildProcess>> replays;
  for (std::size_t k = 1; k <= datasets.size(); ++k) {
    const std::string car = "car" + std::to_string(k);
    replays.push_back(std::make_unique<ChildProcess>(
        std::vector<std::string>{binDir() + "/lanegeo", "replay", datasets[k - 1], "--namespace", car, "--rate", o.rate,
                                 "--max-frames", std::to_string(o.frames), "--record", tmp / (car + ".tum"),
                                 "--timeout-ms", std::to_string(o.timeout_ms), "--discovery-timeout-ms",
                                 std::to_string(o.discovery_timeout_ms), "--domain", std::to_string(domain),
                                 "--dds-profile", o.profile.empty() ? loopbackProfile() : o.profile,
                                 "--reliability", o.reliability},
        tmp / (car + ".out"), tmp / (car + ".err")));
  }
  return replays;
}

std::string fleetShardYaml(const std::string& shard_id) {
  return "  workers: 1\n  fleet:\n    enabled: true\n    pattern: \"car[0-9]+\"\n    shard_id: " + shard_id +
         "\n    shard_lease_s: 1.0\n    snapshot_period_s: 1.0\n";
}

std::string simulateServedDataset(const TempDir& tmp, const std::string& scenario,
                                  std::uint64_t seed, const std::string& extra_service_yaml) {
  const std::string ds = tmp / "ds";
  simulateDataset(scenario, seed, ds);
  ServiceConfigSpec spec;
  spec.startup_map = ds + "/map.osm";
  spec.allowed_dirs = {tmp.path()};
  spec.extra_service_yaml = extra_service_yaml;
  writeServiceConfig(tmp / "lanegeo.yaml", spec);
  return ds;
}

double maxPositionDifference(const std::vector<core::StampedPose>& a,
                             const std::vector<core::StampedPose>& b, std::size_t* matched) {
  double worst = 0.0;
  std::size_t n = 0, j = 0;
  for (const auto& p : a) {
    while (j < b.size() && b[j].stamp < p.stamp - 1e-6) ++j;
    if (j == b.size() || std::abs(b[j].stamp - p.stamp) > 1e-6) continue;
    worst = std::max(worst, std::hypot(p.pose.x - b[j].pose.x, p.pose.y - b[j].pose.y));
    ++n;
  }
  if (matched != nullptr) *matched = n;
  return worst;
}

}  // namespace lanegeo::test
