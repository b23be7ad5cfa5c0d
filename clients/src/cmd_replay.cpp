// `lanegeo replay DATASET`: publishes a dataset's odometry and detections to a running
// lanegeo-service over DDS and records the geo-referenced poses it publishes back.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <stdexcept>

#include "commands.hpp"
#include "dds_percentiles.hpp"
#include "dds_replayer.hpp"
#include "lanegeo/dds/convert.hpp"
#include "lanegeo/io/io_error.hpp"
#include "lanegeo/io/tum.hpp"

namespace lanegeo::cli {
namespace {

struct ReplayOptions {
  std::string dataset;
  std::string rate = "1";            // 1 | 10 | any positive factor | max
  std::string record_path;           // TUM file of the poses received; empty = none
  std::string reliability = "best_effort";
  int timeout_ms = 2000;             // per frame (max) / after the last frame (paced)
  int discovery_timeout_ms = 10000;  // for the service to match
  std::size_t max_frames = 0;        // 0 = the whole drive
  double drop_percent = 0.0;         // fault injection: % of outgoing sample messages lost
  std::uint64_t drop_seed = 1;
  DdsClientOptions dds;
};

ReplaySettings settingsOf(const ReplayOptions& o) {
  ReplaySettings s;
  s.pose_timeout = std::chrono::milliseconds(o.timeout_ms);
  if (o.max_frames > 0) s.max_frames = o.max_frames;
  if (o.rate == "max") {
    s.closed_loop = true;
    return s;
  }
  std::size_t used = 0;
  try {
    s.rate = std::stod(o.rate, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != o.rate.size() || !(s.rate > 0.0) || !std::isfinite(s.rate)) {
    throw std::invalid_argument("--rate: expected a positive factor (1, 10, ...) or 'max', got '" +
                                o.rate + "'");
  }
  return s;
}

int runReplay(const ReplayOptions& o) {
  ReplaySettings settings;
  ReplayInput input;
  try {
    settings = settingsOf(o);
    input = openReplayInput(o.dataset);
  } catch (const std::exception& e) {
    std::cerr << "lanegeo replay: " << e.what() << "\n";
    return 2;
  }
  const auto reliability =
      o.reliability == "reliable" ? dds::Reliability::Reliable : dds::Reliability::BestEffort;
  DdsClientOptions dds_options = o.dds;
  dds_options.wire_faults.drop_fraction = o.drop_percent / 100.0;
  dds_options.wire_faults.seed = o.drop_seed;
  dds_options.wire_faults.counters = std::make_shared<dds::WireFaultCounters>();
  ServiceLink link(dds_options, reliability, "lanegeo_replay");
  link.waitForService(std::chrono::milliseconds(o.discovery_timeout_ms));
  Replayer replayer(link, input);
  ReplayResult r;
  try {
    r = replayer.run(settings);
  } catch (const io::IoError& e) {
    std::cerr << "lanegeo replay: " << e.what() << "\n";
    return 2;
  }
  const auto latency = summarizeLatency(r.latency_ms);
  std::cout << std::fixed << std::setprecision(1) << "replay " << input.name << " at rate "
            << o.rate << (settings.closed_loop ? " (closed loop)" : "") << "\n"
            << "  sent " << r.frames_sent << " frames (" << r.odometry_sent << " odometry)"
            << ", received " << r.poses_received << " poses, dropped by the service "
            << r.dropped_by_service << ", timed out " << r.timed_out
            << ", write failures " << r.write_failures << "\n"
            << "  throughput " << (r.wall_s > 0 ? static_cast<double>(r.poses_received) / r.wall_s : 0.0)
            << " frames/s over " << std::setprecision(2) << r.wall_s << " s"
            << std::setprecision(2) << ", latency p50 " << latency.p50_ms << " ms, p99 "
            << latency.p99_ms << " ms, max " << latency.max_ms << " ms\n";
  if (dds_options.wire_faults.active()) {
    const auto& c = *dds_options.wire_faults.counters;
    std::cout << "  wire faults: dropped " << c.dropped << " of " << c.user_data_messages
              << " messages with samples (--drop-percent " << o.drop_percent << ", seed "
              << o.drop_seed << ")\n";
  }
  if (!o.record_path.empty()) {
    const auto trajectory = receivedTrajectory(link.poses());
    io::writeTum(o.record_path, trajectory);
    std::cout << "  recorded " << trajectory.size() << " poses to " << o.record_path << "\n";
  }
  return r.frames_sent > 0 && r.poses_received == 0 ? 1 : 0;
}

}  // namespace

void addReplayCommand(CLI::App& app) {
  auto o = std::make_shared<ReplayOptions>();
  auto* cmd = app.add_subcommand(
      "replay", "Publish a dataset to a running lanegeo-service and record the poses it returns");
  cmd->add_option("dataset", o->dataset, "Dataset directory, or sim:SCENARIO[:SEED]")->required();
  cmd->add_option("--rate", o->rate,
                  "Speed-up of the recorded spacing (1, 10, ...) or 'max' (closed loop)")
      ->capture_default_str();
  cmd->add_option("--record", o->record_path, "Write the poses received as TUM to this file");
  cmd->add_option("--reliability", o->reliability, "Reliability of the input writers")
      ->check(CLI::IsMember({"best_effort", "reliable"}))
      ->capture_default_str();
  cmd->add_option("--timeout-ms", o->timeout_ms,
                  "Wait per frame for its pose (max), or after the last frame (paced)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--discovery-timeout-ms", o->discovery_timeout_ms,
                  "Wait for the service's endpoints to match")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--max-frames", o->max_frames, "Send at most this many frames (0: all)");
  cmd->add_option("--drop-percent", o->drop_percent,
                  "Fault injection: drop this % of the outgoing messages that carry samples "
                  "(seeded; discovery and acknowledgements pass)")
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
  cmd->add_option("--drop-seed", o->drop_seed, "Seed of the --drop-percent decisions")
      ->capture_default_str();
  addDdsClientOptions(*cmd, o->dds);
  cmd->callback([o] { throw CliExit{runReplay(*o)}; });
}

}  // namespace lanegeo::cli
