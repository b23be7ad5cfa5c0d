// The fleet service's shards against a fake fleet edge, without DDS: which vehicles a shard
// serves as other shards come and go (rendezvous owners, lost vehicles' entities deleted
// after a final snapshot), the periodic snapshots, and the warm start of a gained vehicle
// from another shard's snapshot (TRACKING at its first frame where a cold start is not).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <thread>

#include "fake_fleet_edge.hpp"
#include "lanegeo/core/prior_interpolation.hpp"
#include "lanegeo/io/map_writer.hpp"
#include "lanegeo/service/fleet_service.hpp"
#include "lanegeo/service/rendezvous.hpp"
#include "lanegeo/sim/scenarios.hpp"

namespace {

namespace fs = std::filesystem;
using namespace lanegeo;
using test::eventually;
using test::FakeFleetEdge;

/// "/car1" .. "/carN", sorted as FleetService::vehicles() returns them.
std::vector<std::string> cars(int n) {
  std::vector<std::string> out;
  for (int k = 1; k <= n; ++k) out.push_back("/car" + std::to_string(k));
  std::sort(out.begin(), out.end());
  return out;
}

service::ServiceConfig shardConfig(const std::string& id) {
  service::ServiceConfig c;
  c.workers = 2;
  c.fleet.enabled = true;
  c.fleet.shard_id = id;
  c.fleet.snapshot_period_s = 0.2;
  c.fleet.join_grace_s = 0.0;  // claims at once (the join grace has a test of its own)
  c.diagnostics_period_s = 0.2;
  return c;
}

struct Shard {
  explicit Shard(const service::ServiceConfig& config)
      : fleet(config, test::fakeFleetEdgeInto(edge)) {
    fleet.start();
  }
  FakeFleetEdge* edge = nullptr;
  service::FleetService fleet;
};

std::vector<std::string> ownedBy(const std::string& shard, const std::vector<std::string>& vehicles,
                                 const std::vector<std::string>& live) {
  std::vector<std::string> out;
  for (const auto& v : vehicles)
    if (service::ownerOf(v, live) == shard) out.push_back(v);
  return out;
}

TEST(FleetShards, ServesTheVehiclesItOwnsAsShardsComeAndGo) {
  Shard a(shardConfig("shard-a"));
  EXPECT_EQ(a.fleet.shardId(), "shard-a");
  const auto all = cars(12);
  for (const auto& v : all) a.edge->callbacks.on_vehicle_seen(v);
  ASSERT_TRUE(eventually([&] { return a.fleet.vehicles() == all; }));  // alone: every vehicle
  // shard-b announces itself: shard-a keeps only its own, the others' entities are deleted.
  a.edge->callbacks.on_shard_alive("shard-b");
  const auto mine = ownedBy("shard-a", all, {"shard-a", "shard-b"});
  ASSERT_FALSE(mine.empty());
  ASSERT_LT(mine.size(), all.size());
  ASSERT_TRUE(eventually([&] { return a.fleet.vehicles() == mine; }));
  EXPECT_EQ(a.fleet.liveShards(), (std::vector<std::string>{"shard-a", "shard-b"}));
  EXPECT_EQ(a.edge->deleted, static_cast<int>(all.size() - mine.size()));
  EXPECT_EQ(a.fleet.counters().vehicles_handed_over, all.size() - mine.size());
  // A third shard: shard-a loses only what shard-c now owns.
  a.edge->callbacks.on_shard_alive("shard-c");
  const auto mine3 = ownedBy("shard-a", all, {"shard-a", "shard-b", "shard-c"});
  ASSERT_TRUE(eventually([&] { return a.fleet.vehicles() == mine3; }));
  for (const auto& v : mine3) EXPECT_NE(std::find(mine.begin(), mine.end(), v), mine.end()) << v;
  // Both leave (their leases expired): every vehicle again, the gained ones cold (no
  // snapshot: they never ran a frame).
  a.edge->callbacks.on_shard_gone("shard-b");
  a.edge->callbacks.on_shard_gone("shard-c");
  a.edge->callbacks.on_shard_gone("shard-a");  // itself: ignored
  ASSERT_TRUE(eventually([&] { return a.fleet.vehicles() == all; }));
  EXPECT_EQ(a.fleet.liveShards(), (std::vector<std::string>{"shard-a"}));
  EXPECT_EQ(a.fleet.counters().vehicles_admitted, all.size() + (all.size() - mine3.size()));
  a.fleet.stop();
}

TEST(FleetShards, AStartingShardClaimsNoVehicleBeforeItKnowsTheLiveShards) {
  service::ServiceConfig config = shardConfig("shard-c");
  config.fleet.join_grace_s = 4.0;  // alone it would wait 4 s; another shard: 1 s of a stable live set
  Shard c(config);
  const auto all = cars(12);
  for (const auto& v : all) c.edge->callbacks.on_vehicle_seen(v);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_TRUE(c.fleet.vehicles().empty()) << "claimed vehicles before knowing the other shards";
  c.edge->callbacks.on_shard_alive("shard-a");
  c.edge->callbacks.on_shard_alive("shard-b");
  const auto mine = ownedBy("shard-c", all, {"shard-a", "shard-b", "shard-c"});
  ASSERT_FALSE(mine.empty());
  ASSERT_TRUE(eventually([&] { return c.fleet.vehicles() == mine; }));
  EXPECT_EQ(c.fleet.counters().vehicles_admitted, mine.size()) << "only its own, never the others'";
  EXPECT_EQ(c.fleet.counters().vehicles_handed_over, 0U);
  c.fleet.stop();
}

TEST(FleetShards, GainedVehicleWarmStartsFromTheOtherShardsSnapshot) {
  const fs::path root = fs::temp_directory_path() / ("lanegeo_shards_" + std::to_string(getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  const io::Projection local{io::Projection::Type::Local, {49.0, 8.4}};
  const sim::SimulatedDrive drive = sim::simulateScenario("rural", 7);
  io::writeMap((root / "map.osm").string(), drive.map, {local, io::MapFormat::Osm});
  service::ServiceConfig config = shardConfig("shard-b");
  config.maps.allowed_dirs = {root.string()};
  config.maps.projection = local;
  config.maps.startup = (root / "map.osm").string();
  config.localizer.dcsac.time_budget_ms = 1e6;
  config.localizer.graph.max_solver_time_s = 1e3;
  // shard-a served /car1 for 100 frames (a Localizer run directly), then died; its last
  // snapshot 1.1 s before the frame shard-b sees first (a lease and a bit).
  service::MapRequest request;
  request.url = config.maps.startup;
  const auto map = service::loadMap(request, config.maps, config.localizer.map).map;
  core::Localizer first(config.localizer, config.seed);
  first.setMap(map->map);
  core::Estimate last;
  for (std::size_t i = 0; i < 100; ++i) {
    const auto& d = drive.detections[i];
    last = first.process({d.stamp, core::interpolatePose(drive.odometry, d.stamp).pose, d.markings});
  }
  ASSERT_EQ(last.state, core::TrackingState::Tracking) << last.reason;
  const double tracking_error = (last.pose.translation() - drive.groundtruth[99].pose.translation()).norm();

  // shard-b gets /car1 (its snapshot read) and /car2 (the same drive, no snapshot) from
  // frame 110 on.
  Shard b(config);
  b.edge->callbacks.on_snapshot({"/car1", "shard-a", first.snapshot()});
  b.edge->callbacks.on_snapshot({"/car1", "shard-a", core::TrackSnapshot{}});  // older: ignored
  for (const char* ns : {"/car1", "/car2"}) b.edge->callbacks.on_vehicle_seen(ns);
  ASSERT_TRUE(eventually([&] { return b.fleet.vehicles().size() == 2; }));
  for (const char* ns : {"/car1", "/car2"})
    for (const auto& p : drive.odometry) b.edge->vehicle(ns)->callbacks.on_odometry(p);
  constexpr std::size_t kFirst = 110, kFrames = 10;
  for (std::size_t i = kFirst; i < kFirst + kFrames; ++i) {
    for (const char* ns : {"/car1", "/car2"}) {
      auto frame = drive.detections[i];
      b.edge->vehicle(ns)->callbacks.on_detections(std::move(frame));
    }
    for (const char* ns : {"/car1", "/car2"}) {
      auto* v = b.edge->vehicle(ns);
      ASSERT_TRUE(v->waitUntil([&] { return v->statuses.size() >= i - kFirst + 1; })) << ns << " frame " << i;
    }
  }
  EXPECT_EQ(b.fleet.counters().warm_starts, 1U);
  EXPECT_EQ(b.fleet.counters().cold_starts, 1U);
  // Its summary: one handover, warm (/car2 is new to the fleet: its cold start is no
  // handover), both vehicles, every frame.
  ASSERT_TRUE(eventually([&] {
    std::lock_guard<std::mutex> lock(b.edge->mutex);
    return !b.edge->fleet_status.empty() && b.edge->fleet_status.back().frames_processed == 2 * kFrames;
  }));
  {
    std::lock_guard<std::mutex> lock(b.edge->mutex);
    const service::ShardStatusReport& st = b.edge->fleet_status.back();
    EXPECT_EQ(st.shard_id, "shard-b");
    EXPECT_EQ(st.vehicles, 2U);
    EXPECT_EQ(st.handovers_warm, 1U);
    EXPECT_EQ(st.handovers_cold, 0U);
    EXPECT_EQ(st.handed_over, 0U);
    std::size_t samples = 0;
    for (const auto& s : b.edge->fleet_status) samples += s.latency.samples;
    EXPECT_LE(samples, 2 * kFrames);  // the last frames' samples may be in the next summary
  }
  auto* warm = b.edge->vehicle("/car1");
  auto* cold = b.edge->vehicle("/car2");
  {
    std::lock_guard<std::mutex> lock(warm->mutex);
    // Resumed as it was handed over (TRACKING or, on a bad frame since, DEGRADED): never
    // INITIALIZING.
    EXPECT_NE(warm->statuses.front().state, core::TrackingState::Initializing) << warm->statuses.front().reason;
    EXPECT_EQ(warm->statuses.back().state, core::TrackingState::Tracking) << warm->statuses.back().reason;
    ASSERT_FALSE(warm->poses.empty());
    EXPECT_DOUBLE_EQ(warm->poses.front().stamp, drive.detections[kFirst].stamp);
    const double e = (warm->poses.front().pose.translation() - drive.groundtruth[kFirst].pose.translation()).norm();
    // The odometry's dead reckoning over the gap is in it: within 0.3 m of the error the
    // track had when it was handed over.
    EXPECT_LE(e, tracking_error + 0.3) << "error at the handover " << tracking_error << " m";
  }
  {
    // Cold: a fresh track (this drive's start is re-acquired at once, so its state says
    // little; the counters above tell the two apart).
    std::lock_guard<std::mutex> lock(cold->mutex);
    EXPECT_EQ(cold->statuses.size(), kFrames);
  }
  // Both vehicles' tracks go out as snapshots of shard-b, newer than shard-a's.
  ASSERT_TRUE(eventually([&] {
    std::lock_guard<std::mutex> lock(b.edge->mutex);
    int n = 0;
    for (const auto& s : b.edge->snapshots)
      n += s.shard == "shard-b" && s.track.stamp >= drive.detections[kFirst + kFrames - 1].stamp ? 1 : 0;
    return n >= 2;
  }));
  b.fleet.stop();
  fs::remove_all(root);
}

}  // namespace
