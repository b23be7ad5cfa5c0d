// `lanegeo fleet-sim` against a spawned `lanegeo-service --fleet` (loopback profile): three
// simulated vehicles of town-rural-hd for 4 s at 10 Hz. What it prints is checked against
// what it records: every vehicle's line (frames, poses, lost, ATE), the ATE recomputed from
// the recorded trajectory and ground truth, the latency distribution and histogram
// recomputed from latency.csv; and the service's diagnostics count the same vehicles and
// frames.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "lanegeo/eval/trajectory_errors.hpp"
#include "lanegeo/io/tum.hpp"
#include "service_test_support.hpp"

namespace lanegeo::test {
namespace {

constexpr int kVehicles = 3;
constexpr int kSeconds = 4;
constexpr int kFrames = 10 * kSeconds;  // --rate 10

struct VehicleLine {
  int frames = 0, poses = 0, lost = 0;
  double ate_m = 0.0, p50_ms = 0.0, p99_ms = 0.0;
};

/// The per-vehicle table of fleet-sim's output, by vehicle.
std::map<std::string, VehicleLine> vehicleLines(const std::string& out) {
  std::map<std::string, VehicleLine> lines;
  const std::regex row(R"((car[0-9]+) +([0-9]+) +([0-9]+) +([0-9]+) +([0-9.na-]+) +([0-9.]+) +([0-9.]+))");
  for (std::sregex_iterator it(out.begin(), out.end(), row), end; it != end; ++it) {
    const auto& m = *it;
    lines[m[1]] = {std::stoi(m[2]), std::stoi(m[3]), std::stoi(m[4]), std::stod(m[5]), std::stod(m[6]), std::stod(m[7])};
  }
  return lines;
}

/// latency.csv: vehicle, stamp_ns, latency_ms (header first).
std::vector<std::pair<std::string, double>> latencyRows(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "vehicle,stamp_ns,latency_ms");
  std::vector<std::pair<std::string, double>> rows;
  while (std::getline(in, line)) {
    const auto a = line.find(','), b = line.rfind(',');
    rows.emplace_back(line.substr(0, a), std::stod(line.substr(b + 1)));
  }
  return rows;
}

/// Nearest rank (as fleet-sim's: the smallest value with at least q % of the values at or below it).
double nearestRank(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q / 100.0 * static_cast<double>(v.size())));
  return v[std::min(v.size() - 1, rank > 0 ? rank - 1 : 0)];
}

TEST(FleetSim, PrintsAndRecordsEveryVehiclesAteAndTheLatencyDistribution) {
  TempDir tmp;
  const std::string lanegeo = binDir() + "/lanegeo";
  const auto map = runCommand({lanegeo, "fleet-sim", "--vehicles", "1", "--scenario", "town-rural-hd", "--duration",
                               std::to_string(kSeconds), "--write-map", tmp / "map.osm", "--no-run"},
                              tmp.path());
  ASSERT_EQ(map.exit_code, 0) << map.out << map.err;
  ServiceConfigSpec spec;
  spec.startup_map = tmp / "map.osm";
  spec.allowed_dirs = {tmp.path()};
  spec.extra_service_yaml = "  workers: 2\n  fleet:\n    enabled: true\n    pattern: \"car[0-9]+\"\n    idle_timeout_s: 120\n";
  writeServiceConfig(tmp / "lanegeo.yaml", spec);
  const std::uint32_t domain = serviceTestDomain();
  DiagnosticsMonitor monitor(domain);
  ServiceUnderTest service(tmp / "lanegeo.yaml", tmp.path(), domain);
  ASSERT_TRUE(service.started()) << service.log();

  const auto run = runCommand({lanegeo, "fleet-sim", "--vehicles", std::to_string(kVehicles), "--scenario",
                               "town-rural-hd", "--duration", std::to_string(kSeconds), "--rate", "10", "--record",
                               tmp / "rec", "--domain", std::to_string(domain), "--dds-profile", loopbackProfile()},
                              tmp.path(), std::chrono::seconds(120));
  std::cout << run.out;
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err << service.log();

  // One line per vehicle; its ATE is the one of the trajectory it recorded.
  const auto lines = vehicleLines(run.out);
  ASSERT_EQ(lines.size(), static_cast<std::size_t>(kVehicles)) << run.out;
  int poses = 0;
  for (int k = 0; k < kVehicles; ++k) {
    const std::string car = "car" + std::to_string(k);
    SCOPED_TRACE(car);
    ASSERT_TRUE(lines.count(car));
    const VehicleLine& l = lines.at(car);
    EXPECT_EQ(l.frames, kFrames);
    EXPECT_EQ(l.lost, l.frames - l.poses);
    EXPECT_GE(l.poses, kFrames * 9 / 10);  // open loop at 10 Hz: a loaded host may drop a few
    poses += l.poses;
    const auto estimate = io::readTum(tmp / ("rec/" + car + ".tum"));
    const auto truth = io::readTum(tmp / ("rec/" + car + "_groundtruth.tum"));
    EXPECT_EQ(estimate.size(), static_cast<std::size_t>(l.poses));
    const double ate = eval::evaluateTrajectory(estimate, truth).ate_rmse_m;
    EXPECT_NEAR(l.ate_m, ate, 0.0005 + 1e-9);  // printed with 3 decimals
    // Sane: the first seconds of a track carry the prior's bias (metres); a track gone
    // astray is tens of metres off.
    EXPECT_TRUE(std::isfinite(l.ate_m));
    EXPECT_LT(l.ate_m, 5.0);
    EXPECT_LE(l.p50_ms, l.p99_ms);
  }

  // The distribution over all frames: that of latency.csv, one row per pose received.
  const auto rows = latencyRows(tmp / "rec/latency.csv");
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(poses));
  std::vector<double> ms;
  for (const auto& [vehicle, value] : rows) {
    EXPECT_TRUE(lines.count(vehicle)) << vehicle;
    EXPECT_GE(value, 0.0);
    ms.push_back(value);
  }
  std::smatch m;
  ASSERT_TRUE(std::regex_search(run.out, m, std::regex(R"(latency \(publish -> pose, ([0-9]+) frames\): p50 ([0-9.]+) p90 ([0-9.]+) p99 ([0-9.]+) p99\.9 ([0-9.]+) max ([0-9.]+) ms)")))
      << run.out;
  EXPECT_EQ(std::stoi(m[1]), poses);
  const double printed[] = {std::stod(m[2]), std::stod(m[3]), std::stod(m[4]), std::stod(m[5]), std::stod(m[6])};
  const double quantile[] = {50, 90, 99, 99.9, 100};
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(printed[i], nearestRank(ms, quantile[i]), 0.005 + 1e-3) << "p" << quantile[i];  // 2 decimals, csv rounding
    if (i > 0) {
      EXPECT_LE(printed[i - 1], printed[i]);
    }
  }
  ASSERT_TRUE(std::regex_search(run.out, m, std::regex(R"(histogram: <5 ms ([0-9]+) <10 ms ([0-9]+) <20 ms ([0-9]+) <50 ms ([0-9]+) <100 ms ([0-9]+) >=100 ms ([0-9]+))")))
      << run.out;
  const double edges[] = {5, 10, 20, 50, 100, 1e300};
  double below = 0.0;
  for (int i = 0; i < 6; ++i) {
    const auto n = std::count_if(ms.begin(), ms.end(), [&](double v) { return v >= below && v < edges[i]; });
    EXPECT_EQ(std::stol(m[static_cast<std::size_t>(i + 1)]), n) << "bin below " << edges[i] << " ms";
    below = edges[i];
  }

  // The service served exactly these vehicles and processed at least every frame with a pose.
  const auto d = monitor.waitFor([&](const auto& v) { return counter(v, "fleet_frames_processed") >= static_cast<std::uint64_t>(poses); },
                                 std::chrono::seconds(10));
  EXPECT_EQ(counter(d, "vehicles"), static_cast<std::uint64_t>(kVehicles));
  EXPECT_EQ(counter(d, "vehicles_admitted"), static_cast<std::uint64_t>(kVehicles));
  EXPECT_GE(counter(d, "fleet_frames_processed"), static_cast<std::uint64_t>(poses));
  EXPECT_LE(counter(d, "fleet_frames_processed"), static_cast<std::uint64_t>(kVehicles * kFrames));
  EXPECT_EQ(service.process().terminate(), std::optional<int>(0)) << service.log();
}

}  // namespace
}  // namespace lanegeo::test
