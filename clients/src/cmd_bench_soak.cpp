// `lanegeo bench soak`: a long closed-loop replay through a lanegeo-service (issue 12): one
// drive looped, each loop's stamps moved past the previous loop's, the service's RSS
// (/proc/PID/status) and the end-to-end latency sampled every --sample-frames frames.
// Reports RSS growth after warm-up, p99 of the last hour of drive against the first, and
// whether every frame got its pose or a drop; writes the samples as CSV and an SVG plot.
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "dds_percentiles.hpp"
#include "dds_replayer.hpp"
#include "dds_service_process.hpp"
#include "soak_report.hpp"

namespace lanegeo::cli {
namespace {

struct SoakOptions {
  std::string dataset;
  std::size_t frames = 864000;       // 24 h at 10 Hz
  std::size_t sample_frames = 5000;  // frames between two samples
  int timeout_ms = 5000;             // per frame
  std::string spawn_service;         // executable; else --service-pid of a running one
  std::string service_config;
  int service_pid = 0;
  std::string csv_path, svg_path;
  DdsClientOptions dds;
};

/// VmRSS of a process in MB (0 when unreadable).
double rssMb(int pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // kB
  }
  return 0.0;
}

/// The dataset with every stamp moved by `offset` seconds.
ReplayInput shiftedInput(const std::string& dataset, double offset) {
  ReplayInput in = openReplayInput(dataset);
  for (auto& r : in.odometry) r.stamp += offset;
  in.next_frame = [next = std::move(in.next_frame), offset](io::DetectionFrame& f) {
    if (!next(f)) return false;
    f.stamp += offset;
    return true;
  };
  return in;
}

int runSoak(const SoakOptions& o) {
  std::unique_ptr<ServiceProcess> service;
  int pid = o.service_pid;
  if (!o.spawn_service.empty()) {
    service = std::make_unique<ServiceProcess>(
        o.spawn_service, std::vector<std::string>{"--config", o.service_config, "--domain",
                                                  std::to_string(o.dds.domain_id), "--dds-profile",
                                                  o.dds.profile_file.empty() ? dds::defaultProfilePath()
                                                                             : o.dds.profile_file});
    pid = service->pid();
  }
  const ReplayInput probe = openReplayInput(o.dataset);
  if (probe.odometry.size() < 2) throw std::invalid_argument(o.dataset + ": fewer than 2 odometry samples");
  // Each loop starts 10 s after the previous one's last odometry stamp.
  const double period = probe.odometry.back().stamp - probe.odometry.front().stamp + 10.0;
  ServiceLink link(o.dds, dds::Reliability::BestEffort, "lanegeo_bench_soak");
  link.waitForService(std::chrono::seconds(20));
  std::cout << "bench soak: " << probe.name << " looped to " << o.frames << " frames, closed loop, service pid "
            << pid << "\n";

  SoakTotals totals(std::min<std::size_t>(36000, o.frames / 2));  // an hour of drive at 10 Hz
  std::vector<SoakSample> samples;
  std::size_t loop = 0;
  const auto start = std::chrono::steady_clock::now();
  // Bounded: every pass sends at least one frame or starts the next loop, and a loop with
  // no frame at all ends the run.
  while (totals.frames_sent < o.frames) {
    ReplayInput input = shiftedInput(o.dataset, static_cast<double>(loop) * period);
    Replayer replayer(link, input);
    std::size_t loop_frames = 0;
    for (bool ended = false; !ended && totals.frames_sent < o.frames;) {
      ReplaySettings s;
      s.closed_loop = true;
      s.pose_timeout = std::chrono::milliseconds(o.timeout_ms);
      const std::size_t due = o.sample_frames - (totals.frames_sent % o.sample_frames);
      s.max_frames = std::min(due, o.frames - totals.frames_sent);
      const ReplayResult r = replayer.run(s);
      ended = r.input_ended;
      loop_frames += r.frames_sent;
      totals.add(r);
      link.poses().clear();
      link.status().clear();
      if (totals.frames_sent % o.sample_frames == 0 || totals.frames_sent == o.frames) {
        samples.push_back(sampleNow(totals, rssMb(pid), start));
        const auto& last = samples.back();
        std::cout << std::fixed << std::setprecision(1) << "  " << last.frames << " frames  RSS " << last.rss_mb
                  << " MB  p50 " << std::setprecision(2) << last.p50_ms << " ms  p99 " << last.p99_ms
                  << " ms  drops " << totals.dropped_by_service << "  timeouts " << totals.timed_out << "\n";
      }
    }
    if (loop_frames == 0) break;
    ++loop;
  }
  const SoakVerdict v = judgeSoak(samples, totals);
  printSoakVerdict(std::cout, v, totals);
  if (!o.csv_path.empty()) writeSoakCsv(o.csv_path, samples);
  if (!o.svg_path.empty()) writeSoakSvg(o.svg_path, samples, probe.name);
  if (service) std::cout << "stopped the service (exit " << service->stop() << ")\n";
  return v.accounted ? 0 : 1;
}

}  // namespace

void addBenchSoakCommand(CLI::App& app) {
  CLI::App* bench = benchGroup(app);
  auto o = std::make_shared<SoakOptions>();
  auto* cmd = bench->add_subcommand("soak", "A long closed-loop replay: the service's RSS and latency over time");
  cmd->add_option("--dataset", o->dataset, "Dataset directory, looped; the service must serve its map")->required();
  cmd->add_option("--frames", o->frames, "Frames in all (864000 = 24 h at 10 Hz)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--sample-frames", o->sample_frames, "Frames between two RSS / latency samples")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--timeout-ms", o->timeout_ms, "Wait per frame for its pose")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--spawn-service", o->spawn_service, "Start this lanegeo-service executable (stopped by PID)");
  cmd->add_option("--service-config", o->service_config, "--config of the spawned service")->needs("--spawn-service");
  cmd->add_option("--service-pid", o->service_pid, "PID of a running service (its RSS is sampled)")
      ->excludes("--spawn-service");
  cmd->add_option("--csv", o->csv_path, "Write the samples (frames, wall_s, rss_mb, p50_ms, p99_ms) here");
  cmd->add_option("--svg", o->svg_path, "Plot RSS and p99 over the frames as SVG here");
  addDdsClientOptions(*cmd, o->dds);
  cmd->callback([o] {
    if (o->spawn_service.empty() == (o->service_pid == 0)) {
      throw CLI::ValidationError("--spawn-service", "give --spawn-service (with --service-config) or --service-pid");
    }
    if (!o->spawn_service.empty() && o->service_config.empty()) {
      throw CLI::ValidationError("--spawn-service", "needs --service-config");
    }
    throw CliExit{runSoak(*o)};
  });
}

}  // namespace lanegeo::cli
