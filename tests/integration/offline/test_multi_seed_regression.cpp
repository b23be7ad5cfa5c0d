// Multi-seed regression (issue 10, "Targets"): the full method on generated drives (urban,
// rural, town-rural; HD-style and aerial-style maps; the envelope noise) over seeds 1-10,
// judged on the MEDIAN of the seeds and on HOW MANY seeds pass, never on one seed. The
// bounds are the and are not loosened: a check that today's method does not meet
// runs under the ctest label `targets` (CMakeLists.txt says which). Each drive is simulated
// and run once per process; its table (median, min, max per figure) is printed, and
// appended to the file named by LANEGEO_MULTI_SEED_TABLE when set.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

#include "multi_seed_runs.hpp"

namespace lanegeo::regression {
namespace {

constexpr const char* kFull = "self_tuning_cov";
constexpr std::size_t kThreads = 2;
// Drives are cut to 1.5-2 km (rural is 0.7 km whole) to keep the suite short.
const DriveCase kDrives[] = {
    {"urban_aerial", "urban-aerial+envelope", 1.5, false, "", 0.0},
    {"urban_hd", "urban-hd+envelope", 1.5, true, "", 0.0},
    {"rural_aerial", "rural-aerial+envelope", 0.0, false, "", 0.0},
    {"rural_hd", "rural-hd+envelope", 0.0, true, "", 0.0},
    {"town_rural_aerial", "town-rural-aerial+envelope", 2.0, false, "", 0.0},
    {"town_rural_hd", "town-rural-hd+envelope", 2.0, true, "", 0.0},
    // A slow drive over the Karlsruhe Lanelet2 example (issue 10: about 3 markings and 14
    // points per frame, 12 % empty frames; the route keeps to painted markings, 80-100 %
    // of its length): the map as drawn (HD-style) and as annotated on aerial imagery.
    {"karlsruhe_slow_hd", "", 0.35, true, "karlsruhe_lanelet2_mapping_example.osm", 22.0},
    {"karlsruhe_slow_aerial", "", 0.35, false, "karlsruhe_lanelet2_mapping_example.osm", 22.0},
};

/// Seeds 1-10; LANEGEO_MULTI_SEED_SEEDS="A-B" runs seeds A..B instead (held-out seeds for
/// a candidate change, README.md "Tests"; the checks then judge those seeds).
std::vector<std::uint64_t> seeds() {
  std::uint64_t first = 1, last = 10;
  if (const char* range = std::getenv("LANEGEO_MULTI_SEED_SEEDS")) {
    unsigned long long a = 0, b = 0;
    if (std::sscanf(range, "%llu-%llu", &a, &b) != 2 || a < 1 || b < a || b - a >= 1000)
      throw std::invalid_argument(std::string("LANEGEO_MULTI_SEED_SEEDS: expected A-B (1 <= A <= B, at most 1000 seeds), got '") + range + "'");
    first = a;
    last = b;
  }
  std::vector<std::uint64_t> s;
  for (std::uint64_t k = first; k <= last; ++k) s.push_back(k);
  return s;
}

const DriveResults& results(const DriveCase& drive) {
  static std::map<std::string, DriveResults> cache;
  if (const auto it = cache.find(drive.name); it != cache.end()) return it->second;
  DriveResults r = runSeeds(drive, seeds(), loadIndependentConfig(kFull), kThreads);
  const std::string table = renderSpreadTable(r);
  std::cout << table << std::flush;
  if (const char* path = std::getenv("LANEGEO_MULTI_SEED_TABLE")) std::ofstream(path, std::ios::app) << table;
  // One line per seed, for paired comparisons of two configs (the same seeds, the same drives).
  if (const char* path = std::getenv("LANEGEO_MULTI_SEED_PER_SEED")) {
    std::ofstream out(path, std::ios::app);
    for (const SeedResult& s : r.seeds) {
      out << drive.name << ',' << s.seed << ',' << s.method.ate_rmse_m << ',' << s.method.lateral_rmse_m << ','
          << s.method.longitudinal_rmse_m << ',' << s.method.ellipse95_share << ',' << s.longest_lost_s << '\n';
    }
  }
  return cache.emplace(drive.name, std::move(r)).first->second;
}

using Figure = std::function<double(const SeedResult&)>;
using Bound = std::function<bool(double)>;

/// The median of `figure` over the seeds meets `bound`.
void expectMedian(const DriveResults& r, const std::string& what, const Figure& figure, const Bound& bound) {
  const Spread s = spreadOf(r, figure);
  EXPECT_TRUE(bound(s.median)) << r.drive.name << ": median " << what << " = " << s.median
                               << " (min " << s.min << " seed " << s.min_seed << ", max " << s.max
                               << " seed " << s.max_seed << ")";
}

/// Every seed meets `bound`; names the seeds that do not.
void expectEverySeed(const DriveResults& r, const std::string& what, const Figure& figure, const Bound& bound) {
  std::ostringstream failing;
  std::size_t passed = 0;
  for (const SeedResult& s : r.seeds) {
    const double v = figure(s);
    if (bound(v)) ++passed;
    else failing << " seed " << s.seed << ": " << v << ";";
  }
  EXPECT_EQ(passed, r.seeds.size()) << r.drive.name << ": " << what << " met on " << passed << " of "
                                    << r.seeds.size() << " seeds; not on" << failing.str();
}

double ate(const SeedResult& s) { return s.method.ate_rmse_m; }
double rpe(const SeedResult& s) { return s.method.rpe_translation_mean_m; }
double jitter(const SeedResult& s) { return s.method.rpe_translation_mean_m / s.odometry.rpe_translation_mean_m; }
double lateral(const SeedResult& s) { return s.method.lateral_rmse_m; }
double excursion(const SeedResult& s) { return s.method.longest_lateral_excursion_s; }
double longitudinal(const SeedResult& s) { return s.method.longitudinal_rmse_m / s.odometry.longitudinal_rmse_m; }
double ellipse(const SeedResult& s) { return s.method.ellipse95_share; }
double coverage(const SeedResult& s) { return s.method.coverage; }
double lost(const SeedResult& s) { return s.longest_lost_s; }

const Bound kAte = [](double v) { return v <= 0.10; };           // aerial-style maps
const Bound kRpe = [](double v) { return v <= 0.06; };           // aerial-style maps
const Bound kJitter = [](double v) { return v <= 1.5; };         // RPE <= 1.5 x odometry's
const Bound kLateral = [](double v) { return v <= 0.05; };       // HD-style maps
const Bound kExcursion = [](double v) { return v <= 1.0; };      // no wrong lane > 1 s
const Bound kLongitudinal = [](double v) { return v <= 1.0; };   // no worse than odometry
const Bound kEllipse = [](double v) { return v >= 0.90 && v <= 0.99; };
const Bound kCoverage = [](double v) { return v == 1.0; };
const Bound kLost = [](double v) { return v <= 5.0; };          // LOST never longer than 5 s

class MultiSeed : public ::testing::TestWithParam<DriveCase> {
 protected:
  void SetUp() override {  // as the other tests over the shared maps: skipped, saying why
    const std::string map = mapPathOf(GetParam());
    if (!map.empty() && !std::filesystem::exists(map))
      GTEST_SKIP() << "shared map " << map << " not found (set LANEGEO_DATA_DIR)";
  }
  const DriveResults& r() const { return results(GetParam()); }
  bool hd() const { return GetParam().hd_map; }
};

#define LANEGEO_ONLY_ON(cond, why) \
  if (!(cond)) GTEST_SKIP() << why

TEST_P(MultiSeed, AerialAteMedian) { LANEGEO_ONLY_ON(!hd(), "aerial-style target"); expectMedian(r(), "ATE (m)", ate, kAte); }
TEST_P(MultiSeed, AerialAteEverySeed) { LANEGEO_ONLY_ON(!hd(), "aerial-style target"); expectEverySeed(r(), "ATE <= 0.10 m", ate, kAte); }
TEST_P(MultiSeed, AerialRpeMedian) { LANEGEO_ONLY_ON(!hd(), "aerial-style target"); expectMedian(r(), "RPE (m)", rpe, kRpe); }
TEST_P(MultiSeed, AerialRpeEverySeed) { LANEGEO_ONLY_ON(!hd(), "aerial-style target"); expectEverySeed(r(), "RPE <= 0.06 m", rpe, kRpe); }
TEST_P(MultiSeed, NoAddedJitterMedian) { expectMedian(r(), "RPE / odometry RPE", jitter, kJitter); }
TEST_P(MultiSeed, NoAddedJitterEverySeed) { expectEverySeed(r(), "RPE <= 1.5 x odometry RPE", jitter, kJitter); }
TEST_P(MultiSeed, HdLateralMedian) { LANEGEO_ONLY_ON(hd(), "HD-style target"); expectMedian(r(), "lateral RMSE (m)", lateral, kLateral); }
TEST_P(MultiSeed, HdLateralEverySeed) { LANEGEO_ONLY_ON(hd(), "HD-style target"); expectEverySeed(r(), "lateral RMSE <= 0.05 m", lateral, kLateral); }
TEST_P(MultiSeed, HdNoWrongLaneMedian) { LANEGEO_ONLY_ON(hd(), "HD-style target"); expectMedian(r(), "longest lateral > 0.5 m (s)", excursion, kExcursion); }
TEST_P(MultiSeed, HdNoWrongLaneEverySeed) { LANEGEO_ONLY_ON(hd(), "HD-style target"); expectEverySeed(r(), "no stretch > 1 s with lateral > 0.5 m", excursion, kExcursion); }
TEST_P(MultiSeed, HdLongitudinalMedian) { LANEGEO_ONLY_ON(hd(), "HD-style target"); expectMedian(r(), "longitudinal RMSE / odometry's", longitudinal, kLongitudinal); }
TEST_P(MultiSeed, HdLongitudinalEverySeed) { LANEGEO_ONLY_ON(hd(), "HD-style target"); expectEverySeed(r(), "longitudinal RMSE <= odometry's", longitudinal, kLongitudinal); }
TEST_P(MultiSeed, EllipseShareMedian) { expectMedian(r(), "95 % ellipse share", ellipse, kEllipse); }
TEST_P(MultiSeed, EllipseShareEverySeed) { expectEverySeed(r(), "95 % ellipse share in [0.90, 0.99]", ellipse, kEllipse); }
TEST_P(MultiSeed, LostAtMost5sEverySeed) { expectEverySeed(r(), "longest LOST <= 5 s", lost, kLost); }
TEST_P(MultiSeed, CoverageEverySeed) { expectEverySeed(r(), "coverage 100 %", coverage, kCoverage); }

INSTANTIATE_TEST_SUITE_P(Drives, MultiSeed, ::testing::ValuesIn(kDrives),
                         [](const ::testing::TestParamInfo<DriveCase>& i) { return i.param.name; });

}  // namespace
}  // namespace lanegeo::regression
