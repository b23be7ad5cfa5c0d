// lanegeo_bench_core, the drives of issue 13: the full method (self_tuning_cov) over a
// multi-lane drive (motorway, ≈ 100 DA-LMR points per frame) and a sparse one (the town
// grid: 8 % of its frames under 30 points, reported apart), each in the HD and the aerial
// map style. Per step (Estimate::timings, wall time of the step) and per frame (per-thread CPU
// time): median / p99 / max, frames per second per core, and the heap allocations per
// frame in steady state (TRACKING, no re-acquisition scan, after the first 100 frames;
// counting operator new, alloc_counter.cpp). The variants other than "current" run the
// previous algorithms kept behind config flags, in the same run, for the ratio: "no_stop"
// with the window solved by Ceres (graph.solver ceres), "no_stop" also without DC-SAC's
// adaptive stop (dcsac.stop_confidence 0), "previous" also with one residual block per
// landmark (graph.compress_line_landmarks false).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "alloc_counter.hpp"
#include "bench_common.hpp"
#include "drive_metrics.hpp"

namespace {

using namespace lanegeo;

const bench::Drive& benchDrive(const std::string& name) {
  static std::map<std::string, bench::Drive> drives;
  auto it = drives.find(name);
  if (it != drives.end()) return it->second;
  // 2 km of motorway (≈ 950 frames), 1.5 km of town (≈ 1500 frames); seed 7 (the eval's).
  const bool motorway = name.rfind("motorway", 0) == 0;
  return drives.emplace(name, bench::makeDrive(name, 7, motorway ? 2.0 : 1.5)).first->second;
}

/// The config of a variant: "current" is the default full method.
core::LocalizerConfig variantConfig(const std::string& variant) {
  core::LocalizerConfig c = core::presetConfig("self_tuning_cov");
  if (variant == "ceres" || variant == "no_stop" || variant == "previous") {
    c.graph.solver = core::WindowSolver::Ceres;  // a ceres::Problem built every solve
  }
  if (variant == "no_stop" || variant == "previous") {
    c.dcsac.stop_confidence = 0.0;  // DC-SAC always scores max_hypotheses
  }
  if (variant == "previous") {
    c.graph.compress_line_landmarks = false;  // one residual block per landmark
  }
  return c;
}

struct Series {
  const char* name;
  std::function<double(const core::Estimate&)> of;
  std::vector<double> values;
};

void BM_Drive(benchmark::State& state, const std::string& drive, const std::string& variant) {
  const bench::Drive& d = benchDrive(drive);
  std::vector<Series> steps = {
      {"S (entropy)", [](const core::Estimate& e) { return e.timings.entropy_ms; }, {}},
      {"preprocess", [](const core::Estimate& e) { return e.timings.preprocess_ms; }, {}},
      {"reacquisition", [](const core::Estimate& e) { return e.timings.reacquisition_ms; }, {}},
      {"local map", [](const core::Estimate& e) { return e.timings.local_map_ms; }, {}},
      {"DC-SAC search", [](const core::Estimate& e) { return e.timings.dcsac_search_ms; }, {}},
      {"DC-SAC refit", [](const core::Estimate& e) { return e.timings.dcsac_refit_ms; }, {}},
      {"landmarks", [](const core::Estimate& e) { return e.timings.covariance_ms; }, {}},
      {"window solve", [](const core::Estimate& e) { return e.timings.solve_ms; }, {}},
      {"covariance", [](const core::Estimate& e) { return e.timings.window_covariance_ms; }, {}},
      {"total (wall)", [](const core::Estimate& e) { return e.timings.total_ms; }, {}},
      {"hypotheses (n)", [](const core::Estimate& e) { return static_cast<double>(e.counts.hypotheses); }, {}},
      {"solver iters (n)", [](const core::Estimate& e) { return static_cast<double>(e.solver_iterations); }, {}},
  };
  std::vector<double> cpu, sparse_cpu, steady_allocs;
  std::vector<core::Pose2> est;
  double points = 0.0;
  for (auto _ : state) {
    core::Localizer loc(variantConfig(variant), 1);
    loc.setMap(d.map);
    core::Estimate e;
    for (std::size_t i = 0; i < d.frames.size(); ++i) {
      const std::uint64_t a0 = bench::threadAllocations();
      const double c0 = bench::threadCpuMs();
      loc.process(d.frames[i], e);  // one Estimate for the drive: its strings' capacity is kept
      const double c = bench::threadCpuMs() - c0;
      const auto allocs = static_cast<double>(bench::threadAllocations() - a0);
      cpu.push_back(c);
      if (e.counts.detection_points < 30) sparse_cpu.push_back(c);
      if (i >= 100 && e.state == core::TrackingState::Tracking && e.counts.reacquisition_hypotheses == 0)
        steady_allocs.push_back(allocs);
      for (Series& s : steps) s.values.push_back(s.of(e));
      est.push_back(e.pose);
      points += static_cast<double>(e.counts.detection_points);
    }
  }
  double cpu_sum = 0.0, alloc_sum = 0.0;
  for (const double c : cpu) cpu_sum += c;
  for (const double a : steady_allocs) alloc_sum += a;
  const bench::DriveMetrics m = bench::driveMetrics(est, d.groundtruth);
  const auto n = static_cast<double>(cpu.size());
  state.counters["frames"] = n;
  state.counters["points_mean"] = points / n;
  state.counters["cpu_median_ms"] = bench::percentile(cpu, 0.5);
  state.counters["cpu_p99_ms"] = bench::percentile(cpu, 0.99);
  state.counters["cpu_max_ms"] = bench::percentile(cpu, 1.0);
  state.counters["fps_per_core"] = 1000.0 * n / cpu_sum;
  state.counters["steady_allocs_per_frame"] = steady_allocs.empty() ? 0.0 : alloc_sum / static_cast<double>(steady_allocs.size());
  state.counters["ate_m"] = m.ate_m;
  std::printf("\n%s / %s: %zu frames, %.1f points/frame, ATE %.4f m, RPE %.4f m\n", drive.c_str(),
              variant.c_str(), cpu.size(), points / n, m.ate_m, m.rpe_m);
  std::printf("  %-16s %9s %9s %9s %9s\n", "step (ms)", "median", "p99", "max", "mean");
  for (const Series& s : steps) {
    double sum = 0.0;
    for (const double v : s.values) sum += v;
    std::printf("  %-16s %9.3f %9.3f %9.3f %9.3f\n", s.name, bench::percentile(s.values, 0.5),
                bench::percentile(s.values, 0.99), bench::percentile(s.values, 1.0),
                sum / static_cast<double>(s.values.size()));
  }
  std::printf("  %-16s %9.3f %9.3f %9.3f %9.3f   %.0f frames/s per core\n", "frame (CPU)",
              bench::percentile(cpu, 0.5), bench::percentile(cpu, 0.99), bench::percentile(cpu, 1.0),
              cpu_sum / n, 1000.0 * n / cpu_sum);
  std::printf("  %-16s %9.3f %9.3f %9.3f   (%zu frames < 30 points)\n", "sparse (CPU)",
              bench::percentile(sparse_cpu, 0.5), bench::percentile(sparse_cpu, 0.99),
              bench::percentile(sparse_cpu, 1.0), sparse_cpu.size());
  // Frames that allocated at all: buffers grow when a frame is larger than every earlier one
  // (high-water marks), so they should thin out along the drive.
  std::size_t allocating = 0, allocating_late = 0;
  for (std::size_t k = 0; k < steady_allocs.size(); ++k) {
    if (steady_allocs[k] <= 0.0) continue;
    ++allocating;
    if (2 * k >= steady_allocs.size()) ++allocating_late;
  }
  state.counters["steady_allocating_frames"] = static_cast<double>(allocating);
  std::printf("  heap allocations per steady-state frame: mean %.2f, median %.0f, max %.0f (%zu frames); "
              "frames that allocated: %zu, %zu of them in the second half\n",
              steady_allocs.empty() ? 0.0 : alloc_sum / static_cast<double>(steady_allocs.size()),
              bench::percentile(steady_allocs, 0.5), bench::percentile(steady_allocs, 1.0), steady_allocs.size(),
              allocating, allocating_late);
  std::fflush(stdout);
}

}  // namespace

#define LANEGEO_DRIVE_BENCH(tag, drive)                                                            \
  BENCHMARK_CAPTURE(BM_Drive, tag##_current, std::string(drive), std::string("current"))          \
      ->Iterations(1)->Unit(benchmark::kMillisecond);                                              \
  BENCHMARK_CAPTURE(BM_Drive, tag##_ceres, std::string(drive), std::string("ceres"))              \
      ->Iterations(1)->Unit(benchmark::kMillisecond);                                              \
  BENCHMARK_CAPTURE(BM_Drive, tag##_no_stop, std::string(drive), std::string("no_stop"))          \
      ->Iterations(1)->Unit(benchmark::kMillisecond);                                              \
  BENCHMARK_CAPTURE(BM_Drive, tag##_previous, std::string(drive), std::string("previous"))        \
      ->Iterations(1)->Unit(benchmark::kMillisecond)

LANEGEO_DRIVE_BENCH(multilane_hd, "motorway-hd");
LANEGEO_DRIVE_BENCH(multilane_aerial, "motorway-aerial");
LANEGEO_DRIVE_BENCH(sparse_hd, "urban-hd");
LANEGEO_DRIVE_BENCH(sparse_aerial, "urban-aerial");
