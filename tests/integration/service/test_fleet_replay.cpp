// lanegeo-service --fleet as a subprocess on the loopback profile: several vehicles, each
// a `lanegeo replay` of its own drive over the same map under its own namespace, served by
// one process at once; every vehicle's poses are the trajectory of `lanegeo run` on its
// dataset (closed loop, no drops), and /diagnostics counts every vehicle.
#include <gtest/gtest.h>

#include <algorithm>

#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "lanegeo/io/tum.hpp"
#include "service_test_support.hpp"

namespace lanegeo::test {
namespace {

// Vehicles and frames per vehicle: sized so the whole test stays well under a minute on
// the 2-core machine (README, "Many vehicles in one process").
constexpr int kVehicles = LANEGEO_FLEET_TEST_VEHICLES;
constexpr int kFramesPerVehicle = 60;

std::string fileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

TEST(FleetReplay, EveryVehicleGetsTheTrajectoryOfItsOfflineRun) {
  TempDir tmp;
  // Distinct drives (seeds 1..N) over the base map; each dataset carries the same map.
  const std::vector<std::string> datasets = simulateFleetDatasets(tmp, kVehicles, 0.15);
  for (std::size_t k = 1; k < datasets.size(); ++k) {
    ASSERT_EQ(fileText(datasets[k] + "/map.osm"), fileText(datasets[0] + "/map.osm"));
  }
  ServiceConfigSpec spec;
  spec.startup_map = datasets[0] + "/map.osm";
  spec.allowed_dirs = {tmp.path()};
  spec.extra_service_yaml = "  workers: 2\n  fleet:\n    enabled: true\n    pattern: \"car[0-9]+\"\n"
                            "    idle_timeout_s: 120\n";
  writeServiceConfig(tmp / "lanegeo.yaml", spec);
  // The method's wall-clock safety nets off, for the service and `lanegeo run` alike: with
  // many vehicles on two cores they would cut solves short and the poses would depend on
  // timing.
  appendNoTimeBudgets(tmp / "lanegeo.yaml");
  const std::uint32_t domain = serviceTestDomain();
  ServiceUnderTest service(tmp / "lanegeo.yaml", tmp.path(), domain);
  ASSERT_TRUE(service.started()) << service.log();

  const auto start = std::chrono::steady_clock::now();
  FleetReplays replay;
  replay.rate = "max";
  replay.frames = kFramesPerVehicle;
  replay.timeout_ms = 20000;
  replay.discovery_timeout_ms = 30000;
  const auto replays = startFleetReplays(tmp, datasets, domain, replay);
  for (auto& r : replays) {
    const auto code = r->wait(std::chrono::seconds(120));
    ASSERT_EQ(code, std::optional<int>(0)) << r->readStdout() << r->readStderr() << service.log();
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << kVehicles << " vehicles x " << kFramesPerVehicle << " frames served in " << wall_s
            << " s (replays started to last pose)\n";

  const auto d = waitForDiagnostics(
      domain, [](const auto& m) { return counter(m, "fleet_frames_processed") >= kVehicles * kFramesPerVehicle; },
      std::chrono::seconds(10));
  EXPECT_EQ(counter(d, "vehicles"), static_cast<std::uint64_t>(kVehicles));
  EXPECT_EQ(counter(d, "fleet_frames_processed"), static_cast<std::uint64_t>(kVehicles * kFramesPerVehicle));
  EXPECT_EQ(counter(d, "fleet_frames_dropped"), 0U);

  for (int k = 1; k <= kVehicles; ++k) {
    const std::string car = "car" + std::to_string(k);
    SCOPED_TRACE(car);
    const std::string ds = datasets[static_cast<std::size_t>(k - 1)];
    const auto offline = runCommand({binDir() + "/lanegeo", "run", ds, "--config", tmp / "lanegeo.yaml", "--out", tmp / ("run-" + car)},
                                    tmp.path(), std::chrono::seconds(120));
    ASSERT_EQ(offline.exit_code, 0) << offline.out << offline.err;
    const auto dds_poses = io::readTum(tmp / (car + ".tum"));
    auto run_poses = io::readTum(tmp / ("run-" + car + "/estimate.tum"));
    ASSERT_GE(run_poses.size(), dds_poses.size());
    ASSERT_GT(dds_poses.size(), static_cast<std::size_t>(kFramesPerVehicle * 9 / 10));
    // The replay sent the first kFramesPerVehicle frames: compare with that prefix (the
    // method is causal, so the offline poses of those frames do not depend on later ones).
    // Every pose received is matched by stamp; a pose lost on the way to the recorder
    // (tolerated above) may be any of them, not only the last.
    run_poses.resize(std::min(run_poses.size(), static_cast<std::size_t>(kFramesPerVehicle)));
    std::size_t matched = 0;
    const double worst = maxPositionDifference(dds_poses, run_poses, &matched);
    EXPECT_EQ(matched, dds_poses.size());
    EXPECT_LE(worst, 1e-3) << "largest |p_dds - p_run| over " << matched << " poses";
  }
  EXPECT_EQ(service.process().terminate(), std::optional<int>(0)) << service.log();
}

}  // namespace
}  // namespace lanegeo::test
