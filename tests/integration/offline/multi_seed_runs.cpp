#include "multi_seed_runs.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "lanegeo/eval/localizer_step.hpp"
#include "lanegeo/eval/offline_runner.hpp"
#include "lanegeo/eval/parallel_for.hpp"
#include "lanegeo/io/localizer_config_yaml.hpp"
#include "lanegeo/io/map_loader.hpp"
#include "lanegeo/sim/map_drive.hpp"
#include "lanegeo/sim/scenarios.hpp"

namespace lanegeo::regression {
namespace {

std::string dataDir() {
  if (const char* env = std::getenv("LANEGEO_DATA_DIR")) return env;
  if (const char* src = std::getenv("LANEGEO_SOURCE_DIR")) return std::string(src) + "/../shared/data";
  return "../shared/data";
}

sim::SimulatedDrive simulate(const DriveCase& drive, std::uint64_t seed) {
  if (!drive.scenario.empty()) {
    sim::ScenarioOptions options;
    options.length_km = drive.length_km;
    return sim::simulateScenario(drive.scenario, seed, options);
  }
  io::MapLoadOptions load;
  load.projection = {io::Projection::Type::Utm, {49.0, 8.4}};
  const io::MapData map = io::loadMap(mapPathOf(drive), load);
  sim::MapDriveSpec spec;
  spec.length_km = drive.length_km;
  spec.speed_limit_kmh = drive.speed_limit_kmh;
  spec.noise = "envelope";
  spec.aerial = !drive.hd_map;
  return sim::simulateMapDrive(map, spec, seed);
}

double longestLost(const std::vector<eval::FrameRecord>& frames) {
  double longest = 0.0, since = 0.0;
  bool lost = false;
  for (const eval::FrameRecord& f : frames) {
    const bool now = f.state.rfind("LOST", 0) == 0;
    if (now && !lost) since = f.stamp;
    if (now) longest = std::max(longest, f.stamp - since);
    lost = now;
  }
  return longest;
}

SeedResult runOne(const DriveCase& drive, std::uint64_t seed, const core::LocalizerConfig& config) {
  const sim::SimulatedDrive d = simulate(drive, seed);
  const eval::LocalizerSteps steps(d.map.markings);
  const eval::OfflineRunResult run =
      eval::runOffline(d.odometry, eval::frameSourceOf(d.detections), steps.make(config));
  SeedResult r;
  r.seed = seed;
  r.frames = d.groundtruth.size();
  r.longest_lost_s = longestLost(run.frames);
  r.method = eval::evaluateTrajectory(run.estimate, run.estimate_covariance, d.groundtruth);
  r.odometry = eval::evaluateTrajectory(d.odometry, d.groundtruth);
  r.method.frames.clear();  // per-frame errors are not needed past this point
  r.odometry.frames.clear();
  return r;
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

std::string mapPathOf(const DriveCase& drive) {
  return drive.map_file.empty() ? std::string() : dataDir() + "/" + drive.map_file;
}

core::LocalizerConfig loadIndependentConfig(const std::string& preset) {
  const char* file = std::getenv("LANEGEO_MULTI_SEED_CONFIG");
  core::LocalizerConfig c = file && *file ? io::loadLocalizerConfig(file) : core::presetConfig(preset);
  c.dcsac.time_budget_ms = 1e9;       // DC-SAC stops at max_hypotheses
  c.graph.max_solver_time_s = 1e6;     // the window solver stops at max_iterations
  return c;
}

DriveResults runSeeds(const DriveCase& drive, const std::vector<std::uint64_t>& seeds,
                      const core::LocalizerConfig& config, std::size_t threads) {
  const auto start = std::chrono::steady_clock::now();
  DriveResults out;
  out.drive = drive;
  out.seeds.resize(seeds.size());
  eval::parallelFor(seeds.size(), threads,
                    [&](std::size_t i) { out.seeds[i] = runOne(drive, seeds[i], config); });
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

double median(std::vector<double> v) {
  if (v.empty()) throw std::invalid_argument("median of nothing");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

Spread spreadOf(const DriveResults& results, const std::function<double(const SeedResult&)>& figure) {
  std::vector<double> values;
  Spread s;
  for (const SeedResult& r : results.seeds) {
    const double v = figure(r);
    const bool first = values.empty(), nan_seen = !first && std::isnan(s.min);
    values.push_back(v);
    if (nan_seen) continue;  // a NaN stays the answer
    if (first || std::isnan(v) || v < s.min) { s.min = v; s.min_seed = r.seed; }
    if (first || std::isnan(v) || v > s.max) { s.max = v; s.max_seed = r.seed; }
  }
  s.median = std::isnan(s.min) ? s.min : median(values);
  return s;
}

std::string renderSpreadTable(const DriveResults& r) {
  struct Row {
    const char* name;
    std::function<double(const SeedResult&)> f;
    int decimals;
  };
  const Row rows[] = {
      {"ATE (m)", [](const SeedResult& s) { return s.method.ate_rmse_m; }, 3},
      {"lateral RMSE (m)", [](const SeedResult& s) { return s.method.lateral_rmse_m; }, 3},
      {"longitudinal RMSE (m)", [](const SeedResult& s) { return s.method.longitudinal_rmse_m; }, 3},
      {"odometry longitudinal RMSE (m)", [](const SeedResult& s) { return s.odometry.longitudinal_rmse_m; }, 3},
      {"RPE (m)", [](const SeedResult& s) { return s.method.rpe_translation_mean_m; }, 3},
      {"odometry RPE (m)", [](const SeedResult& s) { return s.odometry.rpe_translation_mean_m; }, 3},
      {"RPE / odometry RPE", [](const SeedResult& s) { return s.method.rpe_translation_mean_m / s.odometry.rpe_translation_mean_m; }, 2},
      {"longest lateral > 0.5 m (s)", [](const SeedResult& s) { return s.method.longest_lateral_excursion_s; }, 1},
      {"95 % ellipse share", [](const SeedResult& s) { return s.method.ellipse95_share; }, 3},
      {"mean NEES", [](const SeedResult& s) { return s.method.nees_mean; }, 2},
      {"coverage", [](const SeedResult& s) { return s.method.coverage; }, 3},
      {"longest LOST (s)", [](const SeedResult& s) { return s.longest_lost_s; }, 1},
  };
  const std::string what = r.drive.scenario.empty() ? r.drive.map_file : r.drive.scenario;
  std::string out = "#### " + r.drive.name + " (" + what + ", " +
                    std::to_string(r.seeds.size()) + " seeds, " + fixed(r.wall_time_s, 1) + " s)\n\n" +
                    "| figure | median | min (seed) | max (seed) |\n| --- | ---: | ---: | ---: |\n";
  for (const Row& row : rows) {
    const Spread s = spreadOf(r, row.f);
    out += std::string("| ") + row.name + " | " + fixed(s.median, row.decimals) + " | " +
           fixed(s.min, row.decimals) + " (" + std::to_string(s.min_seed) + ") | " +
           fixed(s.max, row.decimals) + " (" + std::to_string(s.max_seed) + ") |\n";
  }
  return out + "\n";
}

}  // namespace lanegeo::regression
