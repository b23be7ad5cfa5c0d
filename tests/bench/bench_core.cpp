// lanegeo_bench_core: per-frame cost of Localizer::process for every preset on the
// simulator's town + rural drive, DC-SAC alone at full Φ on the most informative
// (intersection) frames of three drives, and the per-frame cost with a 10 km vs a 1000 km map.
// Times are per-thread CPU time (the machine is shared; wall time is reported beside it).
#include <benchmark/benchmark.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "drive_metrics.hpp"
#include "lanegeo/core/dc_sac.hpp"
#include "lanegeo/core/localizer.hpp"
#include "lanegeo/core/polyline.hpp"
#include "lanegeo/core/random.hpp"
#include "lanegeo/core/pseudo_entropy.hpp"
#include "lanegeo/sim/scenarios.hpp"

namespace {

using namespace lanegeo;

using bench::Drive;
using bench::makeDrive;
using bench::percentile;
using bench::threadCpuMs;

const Drive& townRural() {
  static const Drive d = makeDrive("town-rural", 1);
  return d;
}

/// Runs `frames` through a fresh Localizer and reports per-frame CPU / wall percentiles.
void runFrames(benchmark::State& state, const std::string& preset,
               const std::shared_ptr<const core::LaneMap>& map, const std::vector<core::Frame>& frames,
               const std::vector<core::Pose2>* groundtruth) {
  std::vector<double> cpu, wall;
  std::vector<core::Pose2> est;
  for (auto _ : state) {
    core::Localizer loc(core::presetConfig(preset), 1);
    loc.setMap(map);
    cpu.clear();
    wall.clear();
    est.clear();
    for (const core::Frame& f : frames) {
      const double c0 = threadCpuMs();
      const auto w0 = std::chrono::steady_clock::now();
      const core::Estimate e = loc.process(f);
      wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - w0).count());
      cpu.push_back(threadCpuMs() - c0);
      est.push_back(e.pose);
    }
  }
  state.counters["frames"] = static_cast<double>(frames.size());
  state.counters["cpu_median_ms"] = percentile(cpu, 0.5);
  state.counters["cpu_p99_ms"] = percentile(cpu, 0.99);
  state.counters["wall_median_ms"] = percentile(wall, 0.5);
  state.counters["wall_p99_ms"] = percentile(wall, 0.99);
  if (groundtruth != nullptr) {
    const bench::DriveMetrics m = bench::driveMetrics(est, *groundtruth);
    state.counters["ate_m"] = m.ate_m;
    state.counters["rpe_m"] = m.rpe_m;
  }
}

void BM_ProcessTownRural(benchmark::State& state, const std::string& preset) {
  const Drive& d = townRural();
  runFrames(state, preset, d.map, d.frames, &d.groundtruth);
}

/// DC-SAC alone at full Φ = (5 m, 5 m, 0.2 rad), predicted pose = the odometry prior, on
/// the 50 most informative frames (most negative pseudo-entropy: junctions) of each of three
/// drives (town-rural, urban, rural; seed 1) whose true correction x̄⁻¹ ⊕ x lies inside Φ
/// (a frame whose answer is outside Φ tells nothing about the search). range(0) = 1: with the
/// adaptive stop (the default), 0: without (dcsac.stop_confidence 0, always max_hypotheses).
/// Accuracy: the planar error of x̄ ⊕ ΔT* against the ground truth; `found` is the share of
/// frames within 0.3 m (τ) of it.
struct FullPhiFrame {
  const Drive* drive = nullptr;
  std::size_t index = 0;
  std::vector<core::DalmrPoint> points;
};

std::vector<FullPhiFrame> fullPhiFrames(const core::LocalizerConfig& cfg) {
  static const Drive urban = makeDrive("urban", 1, 2.0), rural = makeDrive("rural", 1);
  std::vector<FullPhiFrame> out;
  const core::SearchArea phi = cfg.dcsac.maxArea();
  for (const Drive* d : {&townRural(), &urban, &rural}) {
    std::vector<std::pair<double, FullPhiFrame>> by_entropy;
    for (std::size_t i = 0; i < d->frames.size(); ++i) {
      const core::Pose2 truth = d->frames[i].prior.inverse().compose(d->groundtruth[i]);
      if (std::abs(truth.x) > phi.x_m || std::abs(truth.y) > phi.y_m || std::abs(truth.yaw) > phi.yaw_rad)
        continue;
      FullPhiFrame f{d, i, {}};
      std::vector<core::Polyline2> clean;
      for (const core::DetectedMarking& m : d->frames[i].markings) {
        core::CleanedPolyline c = core::cleanPolyline(m.points, 0.01);
        if (c.points.size() < 2) continue;
        const auto p = core::dalmrPoints(c.points, static_cast<std::uint32_t>(clean.size()),
                                         d->map->config().dalmr, 500, m.type);
        f.points.insert(f.points.end(), p.begin(), p.end());
        clean.push_back(std::move(c.points));
      }
      by_entropy.emplace_back(core::pseudoEntropy(clean, cfg.self_tuning.entropy, 500), std::move(f));
    }
    std::sort(by_entropy.begin(), by_entropy.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    for (std::size_t k = 0; k < by_entropy.size() && k < 50; ++k) out.push_back(std::move(by_entropy[k].second));
  }
  return out;
}

void BM_DcSacFullPhi(benchmark::State& state) {
  core::LocalizerConfig cfg = core::presetConfig("dcsac");
  if (state.range(0) == 0) cfg.dcsac.stop_confidence = 0.0;
  static const std::vector<FullPhiFrame> frames = fullPhiFrames(cfg);
  std::vector<double> cpu, error_m;
  std::size_t hypotheses = 0, runs = 0, found = 0;
  core::LocalMap local;
  core::Xoshiro256ss rng(1);
  for (auto _ : state) {
    for (const FullPhiFrame& f : frames) {
      const core::Pose2 predicted = f.drive->frames[f.index].prior;
      local.build(*f.drive->map, predicted.translation(), 60.0, 1.0);
      const double c0 = threadCpuMs();
      const core::DcSacResult r =
          core::runDcSac(f.points, local, predicted, cfg.dcsac.maxArea(), cfg.dcsac, rng);
      cpu.push_back(threadCpuMs() - c0);
      hypotheses += r.hypotheses_tried;
      ++runs;
      error_m.push_back(
          (predicted.compose(r.correction).translation() - f.drive->groundtruth[f.index].translation()).norm());
      if (error_m.back() <= cfg.dcsac.inlier_threshold_m) ++found;
    }
  }
  state.counters["frames"] = static_cast<double>(frames.size());
  state.counters["cpu_median_ms"] = percentile(cpu, 0.5);
  state.counters["cpu_p99_ms"] = percentile(cpu, 0.99);
  state.counters["error_median_m"] = percentile(error_m, 0.5);
  state.counters["error_p90_m"] = percentile(error_m, 0.9);
  state.counters["error_max_m"] = percentile(error_m, 1.0);
  state.counters["found_share"] = static_cast<double>(found) / static_cast<double>(runs);
  state.counters["hypotheses_mean"] = static_cast<double>(hypotheses) / static_cast<double>(runs);
}

/// The rural scenario's own map (≈ 9 km of markings) vs the same plus far-away filler
/// roads up to 1000 km: the drive, the local scene and therefore the work are the same, so
/// any difference is the cost of the map size (k-d tree depth, cache).
std::shared_ptr<const core::LaneMap> mapWithFiller(const Drive& d, double total_km) {
  std::vector<core::MapMarking> markings = d.sim.map.markings;
  double length_m = 0.0;
  for (const core::MapMarking& m : markings) length_m += core::polylineLength(m.points);
  std::uint64_t id = 1ULL << 40;
  for (int road = 0; length_m < total_km * 1000.0; ++road) {  // 3 lines, 1 km each, per road
    const double x0 = 200000.0 + 1100.0 * (road % 100), y0 = 200000.0 + 20.0 * (road / 100);
    for (int l = 0; l < 3; ++l) {
      core::MapMarking m;
      m.id = id++;
      m.type = l == 1 ? core::MarkingType::Dashed : core::MarkingType::Solid;
      m.points = {{x0, y0 + 3.5 * l}, {x0 + 1000.0, y0 + 3.5 * l}};
      markings.push_back(std::move(m));
      length_m += 1000.0;
    }
  }
  return core::LaneMap::build(markings);
}

void BM_MapSize(benchmark::State& state) {
  static const Drive d = makeDrive("rural", 1);
  const double km = static_cast<double>(state.range(0));
  const auto map = km <= 10.0 ? d.map : mapWithFiller(d, km);
  state.counters["map_points"] = static_cast<double>(map->points().size());
  runFrames(state, "self_tuning_cov", map, d.frames, nullptr);
}

}  // namespace

BENCHMARK_CAPTURE(BM_ProcessTownRural, nn, std::string("nn"))->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ProcessTownRural, dcsac, std::string("dcsac"))->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ProcessTownRural, self_tuning, std::string("self_tuning"))->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ProcessTownRural, self_tuning_cov, std::string("self_tuning_cov"))->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ProcessTownRural, dcs, std::string("dcs"))->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ProcessTownRural, gnc, std::string("gnc"))->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DcSacFullPhi)->Arg(1)->Arg(0)->Iterations(10)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MapSize)->Arg(10)->Arg(1000)->Iterations(1)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
