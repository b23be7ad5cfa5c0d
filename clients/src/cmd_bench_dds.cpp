// `lanegeo bench dds`: end-to-end latency through a running lanegeo-service, from
// publishing a detection frame to receiving its pose: p50/p99/max at --rate (10 Hz), then
// the highest frame rate sustained without a drop (doubling, then bisecting, bounded in
// time), each next to the service's own per-frame processing time (lanegeo/status).
// The service must be running with the dataset's map (or --spawn-service starts one).
#include <algorithm>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <unordered_set>

#include "commands.hpp"
#include "dds_percentiles.hpp"
#include "dds_replayer.hpp"
#include "dds_service_process.hpp"

namespace lanegeo::cli {
namespace {

struct BenchOptions {
  std::string dataset = "sim:town-rural";
  double rate_hz = 10.0;        // the fixed-rate measurement
  std::size_t frames = 100;     // frames at --rate
  std::size_t search_frames = 400;  // frames per trial of the rate search
  double search_start_hz = 50.0;
  double search_max_hz = 6400.0;
  double budget_s = 90.0;       // the search stops starting trials after this
  int drain_ms = 2000;
  std::string spawn_service;    // executable; empty = a service is already running
  std::string service_config;   // --config of the spawned service
  DdsClientOptions dds;
};

struct Trial {
  double rate_hz = 0.0;
  ReplayResult replay;
  LatencySummary latency;
  LatencySummary processing;  // from the status samples of the frames sent
  std::uint64_t service_drops = 0;  // increase of the status' frames_dropped
  bool clean() const {
    return replay.frames_sent > 0 && replay.timed_out == 0 && replay.write_failures == 0 &&
           service_drops == 0;
  }
};

std::uint64_t maxDropped(const std::vector<SampleInbox<StatusMsg>::Entry>& status) {
  std::uint64_t m = 0;
  for (const auto& e : status) m = std::max<std::uint64_t>(m, e.msg.frames_dropped());
  return m;
}

Trial runTrial(ServiceLink& link, Replayer& replayer, double rate_hz, std::size_t frames,
               int drain_ms) {
  const std::size_t status_before = link.status().size();
  const std::uint64_t dropped_before = maxDropped(link.status().entries());
  ReplaySettings s;
  s.frames_per_s = rate_hz;
  s.max_frames = frames;
  s.pose_timeout = std::chrono::milliseconds(drain_ms);
  Trial t;
  t.rate_hz = rate_hz;
  t.replay = replayer.run(s);
  t.latency = summarizeLatency(t.replay.latency_ms);
  const std::unordered_set<std::int64_t> sent(t.replay.frame_keys.begin(), t.replay.frame_keys.end());
  std::vector<double> processing;
  const auto status = link.status().entries(status_before);
  for (const auto& e : status) {
    if (sent.count(e.stamp_key) > 0) processing.push_back(e.msg.processing_time_ms());
  }
  t.processing = summarizeLatency(processing);
  const std::uint64_t dropped_after = std::max(dropped_before, maxDropped(status));
  t.service_drops = dropped_after - dropped_before;
  return t;
}

void printTrial(const std::string& label, const Trial& t) {
  std::cout << std::fixed << std::setprecision(2) << std::left << std::setw(14) << label
            << std::right << std::setw(8) << t.rate_hz << " Hz  frames " << std::setw(5)
            << t.replay.frames_sent << "  poses " << std::setw(5) << t.replay.poses_received
            << "  drops " << (t.replay.timed_out + t.service_drops) << "  latency p50 "
            << t.latency.p50_ms << " p99 " << t.latency.p99_ms << " max " << t.latency.max_ms
            << " ms  | service processing p50 " << t.processing.p50_ms << " p99 "
            << t.processing.p99_ms << " ms (" << t.processing.count << " status)\n";
}

int runBench(const BenchOptions& o) {
  std::unique_ptr<ServiceProcess> service;
  if (!o.spawn_service.empty()) {
    std::vector<std::string> args = {"--config", o.service_config, "--domain",
                                     std::to_string(o.dds.domain_id)};
    if (!o.dds.ros_namespace.empty()) args.insert(args.end(), {"--namespace", o.dds.ros_namespace});
    for (const auto& rule : o.dds.remaps) args.insert(args.end(), {"--remap", rule});
    // The loopback profile unless another one was given.
    args.insert(args.end(), {"--dds-profile", o.dds.profile_file.empty() ? dds::defaultProfilePath()
                                                                         : o.dds.profile_file});
    service = std::make_unique<ServiceProcess>(o.spawn_service, args);
    std::cout << "started " << o.spawn_service << " (pid " << service->pid() << ")\n";
  }
  ReplayInput input = openReplayInput(o.dataset);
  ServiceLink link(o.dds, dds::Reliability::BestEffort, "lanegeo_bench");
  link.waitForService(std::chrono::seconds(15));
  Replayer replayer(link, input);
  std::cout << "bench dds: " << input.name << ", domain " << o.dds.domain_id
            << " (end-to-end = publish detection frame -> receive its pose)\n";

  const Trial fixed = runTrial(link, replayer, o.rate_hz, o.frames, o.drain_ms);
  printTrial("fixed rate", fixed);

  const auto start = std::chrono::steady_clock::now();
  auto within_budget = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < o.budget_s;
  };
  std::optional<Trial> best;
  double good = 0.0, bad = 0.0;
  constexpr int kMaxTrials = 16;
  int trials = 0;
  for (double r = o.search_start_hz; r <= o.search_max_hz && within_budget() && trials < kMaxTrials;
       r *= 2.0, ++trials) {
    const Trial t = runTrial(link, replayer, r, o.search_frames, o.drain_ms);
    printTrial("search", t);
    if (t.replay.input_ended && t.replay.frames_sent < o.search_frames) break;
    if (!t.clean()) {
      bad = r;
      break;
    }
    good = r;
    best = t;
  }
  for (int i = 0; i < 3 && bad > 0.0 && good > 0.0 && within_budget() && trials < kMaxTrials;
       ++i, ++trials) {
    const double r = 0.5 * (good + bad);
    const Trial t = runTrial(link, replayer, r, o.search_frames, o.drain_ms);
    printTrial("bisect", t);
    if (t.clean()) {
      good = r;
      best = t;
    } else {
      bad = r;
    }
  }
  if (best) {
    printTrial("max sustained", *best);
  } else {
    std::cout << "max sustained: no trial without drops (from " << o.search_start_hz << " Hz)\n";
  }
  std::cout << "targets: p99 <= 10 ms at 10 Hz: "
            << (fixed.clean() && fixed.latency.p99_ms <= 10.0 ? "met" : "NOT met")
            << "; >= 200 frames/s without drops: " << (good >= 200.0 ? "met" : "NOT met")
            << (bad > 0.0 ? "" : " (search ended before a drop)") << "\n";
  if (service) {
    std::cout << "stopped the service (exit " << service->stop() << ")\n";
  }
  return 0;
}

}  // namespace

void addBenchDdsCommand(CLI::App& app) {
  CLI::App* bench = benchGroup(app);
  auto o = std::make_shared<BenchOptions>();
  auto* cmd = bench->add_subcommand(
      "dds", "End-to-end latency and sustained rate through a running lanegeo-service");
  cmd->add_option("--dataset", o->dataset, "Dataset directory or sim:SCENARIO[:SEED]; the "
                                           "service must serve its map")
      ->capture_default_str();
  cmd->add_option("--rate", o->rate_hz, "Rate of the fixed-rate measurement (Hz)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--frames", o->frames, "Frames of the fixed-rate measurement")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--search-frames", o->search_frames, "Frames per trial of the rate search")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--search-budget-s", o->budget_s, "No new search trial after this long")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--spawn-service", o->spawn_service,
                  "Start this lanegeo-service executable as a child (stopped by PID at the end)");
  cmd->add_option("--service-config", o->service_config, "--config of the spawned service")
      ->needs("--spawn-service");
  addDdsClientOptions(*cmd, o->dds);
  cmd->callback([o] {
    if (!o->spawn_service.empty() && o->service_config.empty()) {
      throw CLI::ValidationError("--spawn-service", "needs --service-config");
    }
    throw CliExit{runBench(*o)};
  });
}

}  // namespace lanegeo::cli
