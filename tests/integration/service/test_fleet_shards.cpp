// Two lanegeo-service --fleet shards as subprocesses on the loopback profile split six
// real-time `lanegeo replay` vehicles by rendezvous hashing (each served by exactly one:
// the shards' vehicle counts are the hash's and add up to six); `kill -9` of one shard
// moves its vehicles to the other, whose poses resume within 2 s, warm-started from the
// dead shard's snapshots, at the vehicle's normal error.
#include <gtest/gtest.h>
#include <signal.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <thread>

#include "lanegeo/io/tum.hpp"
#include "lanegeo/service/rendezvous.hpp"
#include "service_test_support.hpp"

namespace lanegeo::test {
namespace {

constexpr int kVehicles = 6;
constexpr int kFrames = 160;          // 16 s at 10 Hz per vehicle
constexpr double kKillAfterS = 7.0;   // after the replays started
const std::vector<std::string> kShards = {"shard-a", "shard-b"};

bool isShard(const std::map<std::string, std::string>& d, const std::string& shard) {
  return d.count("shard_id") && d.at("shard_id") == shard;
}

/// Position error (m) of each pose against the ground truth at the same stamp.
std::map<double, double> errorsByStamp(const std::vector<core::StampedPose>& poses,
                                       const std::vector<core::StampedPose>& truth) {
  std::map<std::int64_t, Eigen::Vector2d> gt;
  for (const auto& p : truth) gt[std::llround(p.stamp * 1e6)] = p.pose.translation();
  std::map<double, double> out;
  for (const auto& p : poses) {
    const auto it = gt.find(std::llround(p.stamp * 1e6));
    if (it != gt.end()) out[p.stamp] = (p.pose.translation() - it->second).norm();
  }
  return out;
}

TEST(FleetShards, TwoShardsSplitTheVehiclesAndTheSurvivorTakesOverWarmAfterAKill) {
  TempDir tmp;
  const std::vector<std::string> datasets = simulateFleetDatasets(tmp, kVehicles, 0.4);
  const std::uint32_t domain = serviceTestDomain();
  DiagnosticsMonitor diagnostics(domain);
  std::vector<std::unique_ptr<ServiceUnderTest>> shards;
  for (const auto& id : kShards) {
    ServiceConfigSpec spec;
    spec.startup_map = datasets[0] + "/map.osm";
    spec.allowed_dirs = {tmp.path()};
    spec.extra_service_yaml = fleetShardYaml(id);
    writeServiceConfig(tmp / (id + ".yaml"), spec);
    shards.push_back(std::make_unique<ServiceUnderTest>(tmp / (id + ".yaml"), tmp.path(), domain));
    ASSERT_TRUE(shards.back()->started()) << shards.back()->log();
  }
  for (const auto& id : kShards) {
    const auto d = diagnostics.waitFor([&](const auto& m) { return isShard(m, id) && counter(m, "shards_live") == 2; },
                                       std::chrono::seconds(10));
    ASSERT_EQ(counter(d, "shards_live"), 2U) << id << " does not see both shards";
  }
  std::map<std::string, std::string> owner;
  std::map<std::string, std::uint64_t> expected_count;
  for (int k = 1; k <= kVehicles; ++k) {
    const std::string ns = "/car" + std::to_string(k);
    owner[ns] = service::ownerOf(ns, kShards);
    expected_count[owner[ns]]++;
  }
  ASSERT_GT(expected_count["shard-a"], 0U);  // the hash splits these six names
  ASSERT_GT(expected_count["shard-b"], 0U);

  const auto start = std::chrono::steady_clock::now();
  FleetReplays replay;
  replay.frames = kFrames;
  const auto replays = startFleetReplays(tmp, datasets, domain, replay);
  // (b) the split while both run: each shard serves exactly its rendezvous share (read
  // until the kill is due: the replays' discovery takes a moment).
  const auto kill_at = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                   std::chrono::duration<double>(kKillAfterS));
  for (const auto& id : kShards) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(kill_at - std::chrono::steady_clock::now());
    const auto d = diagnostics.waitFor(
        [&](const auto& m) { return isShard(m, id) && counter(m, "vehicles") == expected_count[id]; }, left);
    EXPECT_EQ(counter(d, "vehicles"), expected_count[id]) << id << " (or no diagnostics of it before the kill)";
  }
  std::this_thread::sleep_until(kill_at);
  const double kill_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(::kill(shards[0]->process().pid(), SIGKILL), 0);
  ASSERT_EQ(shards[0]->process().wait(std::chrono::seconds(5)), std::optional<int>(128 + SIGKILL));

  for (auto& r : replays) {
    const auto code = r->wait(std::chrono::seconds(60));
    ASSERT_EQ(code, std::optional<int>(0)) << r->readStdout() << r->readStderr() << shards[1]->log();
  }
  const auto after = diagnostics.waitFor(
      [&](const auto& m) { return isShard(m, "shard-b") && counter(m, "vehicles") == kVehicles; }, std::chrono::seconds(10));
  EXPECT_EQ(counter(after, "vehicles"), static_cast<std::uint64_t>(kVehicles));
  EXPECT_EQ(counter(after, "shards_live"), 1U);
  EXPECT_EQ(counter(after, "warm_starts"), expected_count["shard-a"]);

  double worst_failover = 0.0;
  for (int k = 1; k <= kVehicles; ++k) {
    const std::string ns = "/car" + std::to_string(k), car = "car" + std::to_string(k);
    SCOPED_TRACE(car + " of " + owner[ns]);
    const auto poses = io::readTum(tmp / (car + ".tum"));
    const auto truth = io::readTum(datasets[static_cast<std::size_t>(k - 1)] + "/groundtruth.tum");
    ASSERT_GT(poses.size(), static_cast<std::size_t>(kFrames / 2));
    const auto errors = errorsByStamp(poses, truth);
    // The largest gap between consecutive poses (the replay is paced at the stamps).
    double gap = 0.0, resume_stamp = 0.0, before_stamp = 0.0;
    for (std::size_t i = 1; i < poses.size(); ++i) {
      if (poses[i].stamp - poses[i - 1].stamp > gap) {
        gap = poses[i].stamp - poses[i - 1].stamp;
        resume_stamp = poses[i].stamp;
        before_stamp = poses[i - 1].stamp;
      }
    }
    if (owner[ns] != "shard-a") {
      EXPECT_LE(gap, 0.5) << "a vehicle of the survivor lost poses";
      continue;
    }
    worst_failover = std::max(worst_failover, gap);
    ASSERT_GE(poses.back().stamp - resume_stamp, 3.0) << "no poses after the kill: " << shards[1]->log();
    EXPECT_LE(gap, 2.0) << "failover: last pose " << before_stamp << " s, next " << resume_stamp << " s";
    // Normal error: the worst of the vehicle's poses from the dead shard after its first 3 s
    // (past its own start-up).
    double normal = 0.0;
    for (const auto& [stamp, e] : errors)
      if (stamp <= before_stamp && stamp >= poses.front().stamp + 3.0) normal = std::max(normal, e);
    ASSERT_TRUE(errors.count(resume_stamp));
    std::cout << car << ": failover " << gap << " s, error before " << normal << " m, first pose after "
              << errors.at(resume_stamp) << " m\n";
    // Within the vehicle's normal error plus the dead reckoning over the gap (up to ~0.5 m
    // over 1-2 s of the simulated odometry, or a quarter of a large error).
    EXPECT_LE(errors.at(resume_stamp), normal + std::max(0.5, 0.25 * normal));
  }
  std::cout << "kill -9 at " << kill_wall_s << " s; shard-a served " << expected_count["shard-a"]
            << ", shard-b " << expected_count["shard-b"] << " of " << kVehicles << " vehicles; worst failover "
            << worst_failover << " s\n";
  EXPECT_EQ(shards[1]->process().terminate(), std::optional<int>(0)) << shards[1]->log();
}

}  // namespace
}  // namespace lanegeo::test
