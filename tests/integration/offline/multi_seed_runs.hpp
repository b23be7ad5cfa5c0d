// The full method over many seeds of one generated drive (the multi-seed regression of
// issue 10): each seed simulates its own drive (road network, route, prior, detections),
// runs one preset over it and scores both the estimate (with its covariance) and the prior.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "lanegeo/core/localizer_config.hpp"
#include "lanegeo/eval/trajectory_errors.hpp"

namespace lanegeo::regression {

struct DriveCase {
  std::string name;      // test name, e.g. "urban_aerial"
  std::string scenario;  // BASE-STYLE+NOISE (sim/scenarios.hpp); empty: a drive over map_file
  double length_km = 0.0;  // cut of the scenario (0: its full length)
  bool hd_map = false;   // dashed lines whole (the HD-style targets apply)
  // A drive over a shared map (LANEGEO_DATA_DIR) with the envelope noise, aerial-style
  // unless hd_map; UTM origin 49.0, 8.4 (the Karlsruhe example's, shared/data/README.md).
  std::string map_file;
  double speed_limit_kmh = 50.0;  // on every lane of map_file
};

// gtest prints a case by its name instead of a byte dump.
inline void PrintTo(const DriveCase& c, std::ostream* os) { *os << c.name; }

struct SeedResult {
  std::uint64_t seed = 0;
  eval::TrajectoryErrors method;    // the preset, with its covariance
  eval::TrajectoryErrors odometry;  // the prior
  std::size_t frames = 0;
  double longest_lost_s = 0.0;  // longest run of frames in state LOST (s)
};

struct DriveResults {
  DriveCase drive;
  std::vector<SeedResult> seeds;  // in seed order
  double wall_time_s = 0.0;
};

/// The preset's config with its two wall-clock safety nets lifted (the DC-SAC time budget,
/// bounded by max_hypotheses, and Ceres' max_solver_time_s, bounded by max_iterations), so
/// that the results do not depend on the machine's load: on a busy machine their 20 ms are
/// hit now and then and change the figures. With LANEGEO_MULTI_SEED_CONFIG naming a YAML file,
/// its `localizer:` section (config/lanegeo.yaml's layout, its own preset) replaces `preset`:
/// a candidate change measured against the same bounds and seeds (README.md, "Tests").
core::LocalizerConfig loadIndependentConfig(const std::string& preset);

/// Path of a map drive's map: LANEGEO_DATA_DIR (else LANEGEO_SOURCE_DIR/../shared/data,
/// else ../shared/data) / drive.map_file; empty for a scenario drive.
std::string mapPathOf(const DriveCase& drive);

/// Runs `config` on `drive` for every seed of `seeds`, `threads` seeds at a time (results do
/// not depend on the thread count).
DriveResults runSeeds(const DriveCase& drive, const std::vector<std::uint64_t>& seeds,
                      const core::LocalizerConfig& config, std::size_t threads);

/// Median of the values (the mean of the two middle ones for an even count).
double median(std::vector<double> values);

/// Median, smallest and largest value of a figure over the seeds, with their seeds; a NaN
/// (a figure that could not be computed) is both the smallest and the largest.
struct Spread {
  double median = 0.0;
  double min = 0.0, max = 0.0;
  std::uint64_t min_seed = 0, max_seed = 0;
};
Spread spreadOf(const DriveResults& results, const std::function<double(const SeedResult&)>& figure);

/// A Markdown table of one drive: per figure the median, the smallest and the largest (the
/// worst seed is the largest error, or either end for a share that must lie in a range).
std::string renderSpreadTable(const DriveResults& results);

}  // namespace lanegeo::regression
