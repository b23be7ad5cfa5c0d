// lanegeo-service --fleet as a subprocess on the loopback profile: several vehicles, each
// a `lanegeo replay` of its own drive over the same map under its own namespace, served by
// one process at once; every vehicle's poses are the trajectory of `lanegeo run` on its
// dataset (closed loop, no drops), and /diagnostics counts every vehicle; the shard's
// summary on lanegeo/fleet/status counts what was replayed to it.
#include <gtest/gtest.h>

#include <algorithm>

#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "fleet_status_reader.hpp"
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

/// lanegeo/fleet/status of the one shard after the replays: what the test sent to it.
void expectFleetStatusCounts(cli::FleetStatusReader& status, std::uint64_t frames) {
  ASSERT_TRUE(status.waitFor([&](const auto& m) { return m.size() == 1 && m.begin()->second.frames_processed() >= frames; },
                             std::chrono::seconds(10)))
      << "no lanegeo/fleet/status counting " << frames << " frames";
  // One summary more: the last frames' latency samples are recorded just after their count.
  const double counted_at = status.latest().begin()->second.stamp();
  ASSERT_TRUE(status.waitFor([&](const auto& m) { return m.begin()->second.stamp() > counted_at; },
                             std::chrono::seconds(10)));
  const auto last = status.latest().begin()->second;
  EXPECT_EQ(last.vehicles(), static_cast<std::uint32_t>(kVehicles));  // one vehicle per replay
  EXPECT_EQ(last.vehicles_admitted(), static_cast<std::uint64_t>(kVehicles));
  EXPECT_EQ(last.vehicles_retired(), 0U);
  EXPECT_EQ(last.shards_live(), 1U);
  EXPECT_EQ(last.frames_processed(), frames);
  for (const std::uint64_t dropped :
       {last.dropped_queue_overflow(), last.dropped_no_odometry(), last.dropped_odometry_not_covered(),
        last.dropped_odometry_too_old(), last.dropped_odometry_gap(), last.dropped_invalid_stamp(),
        last.dropped_out_of_order(), last.dropped_invalid_prior(), last.dropped_internal_error()}) {
    EXPECT_EQ(dropped, 0U);
  }
  EXPECT_EQ(last.handovers_warm() + last.handovers_cold() + last.handed_over(), 0U);  // one shard
  // Each processed frame is one latency sample of exactly one period; the frames per
  // second times each period add up to the frames processed since the first summary.
  const auto history = status.history();
  std::uint64_t samples = 0;
  double integrated = 0.0;
  for (std::size_t k = 0; k < history.size(); ++k) {
    const auto& m = history[k];
    samples += m.latency_samples();
    if (k > 0) integrated += m.frames_per_s() * (m.stamp() - history[k - 1].stamp());
    if (m.latency_samples() == 0) continue;
    // A frame's latency includes its processing: every order statistic is at least as large.
    EXPECT_GE(m.latency_p50_ms(), m.processing_p50_ms());
    EXPECT_GE(m.latency_p99_ms(), m.processing_p99_ms());
    EXPECT_GE(m.latency_p99_ms(), m.latency_p50_ms());
  }
  EXPECT_EQ(samples, frames);
  const double since_first = static_cast<double>(frames - history.front().frames_processed());
  EXPECT_NEAR(integrated, since_first, 0.02 * since_first + 2.0);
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
  // Before the service: its every summary is read.
  dds::ParticipantOptions status_options;
  status_options.profile_file = loopbackProfile();
  status_options.domain_id = domain;
  status_options.name = "test_fleet_status";
  dds::Participant status_participant(status_options);
  cli::FleetStatusReader status(status_participant);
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
  expectFleetStatusCounts(status, static_cast<std::uint64_t>(kVehicles * kFramesPerVehicle));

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
