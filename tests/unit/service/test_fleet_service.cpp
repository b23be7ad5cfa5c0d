// The fleet service against a fake fleet edge, without DDS: admission (pattern,
// max_vehicles), per-vehicle poses equal to the Localizer run directly on each vehicle's
// drive, one shared map, per-vehicle tf, markers and initialpose, and the retirement of silent vehicles (their
// entities deleted).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "fake_fleet_edge.hpp"
#include "lanegeo/io/map_writer.hpp"
#include "lanegeo/service/fleet_node.hpp"
#include "lanegeo/service/fleet_service.hpp"
#include "lanegeo/sim/scenarios.hpp"
#include "reference_poses.hpp"

namespace {

namespace fs = std::filesystem;
using namespace lanegeo;
using test::eventually;
using test::FakeFleetEdge;

constexpr std::size_t kFrames = 25;

TEST(FleetAdmission, AllowListOrPattern) {
  service::FleetConfig f;
  EXPECT_TRUE(service::admitsVehicle(f, "/anything"));
  f.vehicles = {"car7", "/bus/line3"};
  EXPECT_TRUE(service::admitsVehicle(f, "/car7"));
  EXPECT_TRUE(service::admitsVehicle(f, "/bus/line3"));
  EXPECT_FALSE(service::admitsVehicle(f, "/car8"));
  f.pattern = "car[0-9]+";
  EXPECT_TRUE(service::admitsVehicle(f, "/car8"));
  EXPECT_FALSE(service::admitsVehicle(f, "/car8x"));  // whole name
}

TEST(FleetDiscovery, VehicleNamespaceOfALaneMarkingsTopic) {
  EXPECT_EQ(service::vehicleNamespaceOf("rt/car17/lane_markings"), "/car17");
  EXPECT_EQ(service::vehicleNamespaceOf("rt/fleet/car17/lane_markings"), "/fleet/car17");
  EXPECT_EQ(service::vehicleNamespaceOf("rt/lane_markings"), "");  // no namespace
  EXPECT_EQ(service::vehicleNamespaceOf("rt/car17/odometry"), "");
  EXPECT_EQ(service::vehicleNamespaceOf("rt/9car/lane_markings"), "");  // malformed
}

/// A fleet config over `drive`'s map, written to `root`/map.osm as the start-up map.
service::ServiceConfig fleetConfigOver(const sim::SimulatedDrive& drive, const fs::path& root) {
  fs::remove_all(root);
  fs::create_directories(root);
  const io::Projection local{io::Projection::Type::Local, {49.0, 8.4}};
  io::writeMap((root / "map.osm").string(), drive.map, {local, io::MapFormat::Osm});
  service::ServiceConfig config;
  config.maps.allowed_dirs = {root.string()};
  config.maps.projection = local;
  config.maps.startup = (root / "map.osm").string();
  config.diagnostics_period_s = 0.2;
  // Wall-clock safety nets off: with frames of two vehicles solved at once on a loaded
  // machine they would cut a solve short, and the poses would depend on timing.
  config.localizer.dcsac.time_budget_ms = 1e6;
  config.localizer.graph.max_solver_time_s = 1e3;
  config.fleet.enabled = true;
  return config;
}

TEST(FleetService, ServesEachVehicleAsTheLocalizerAloneAndRetiresTheSilent) {
  const fs::path root = fs::temp_directory_path() / ("lanegeo_fleet_" + std::to_string(getpid()));
  // Two vehicles over the same map: car1 from the start of the drive, car2 from frame 40
  // on (a different stream of frames; its session starts fresh there).
  const sim::SimulatedDrive drive = sim::simulateScenario("rural", 7);
  const std::map<std::string, std::size_t> first_frame = {{"/car1", 0}, {"/car2", 40}};
  service::ServiceConfig config = fleetConfigOver(drive, root);
  config.workers = 2;
  config.fleet.pattern = "car[0-9]+";
  config.fleet.max_vehicles = 2;
  // 2 s, times LANEGEO_TEST_TIME_SCALE under sanitizers: there a frame of the other vehicle
  // can take longer than 2 s, and the vehicle waiting for it would retire mid-drive.
  const char* scale = std::getenv("LANEGEO_TEST_TIME_SCALE");
  config.fleet.idle_timeout_s = 2.0 * (scale != nullptr ? std::clamp(std::atof(scale), 1.0, 20.0) : 1.0);
  config.markers.enabled = true;  // per vehicle; the poses below must not change
  service::MapRequest request;  // the reference's copy of the map
  request.url = config.maps.startup;
  const auto map = service::loadMap(request, config.maps, config.localizer.map).map;
  FakeFleetEdge* edge = nullptr;
  service::FleetService fleet(config, test::fakeFleetEdgeInto(edge));
  fleet.start();
  for (const char* ns : {"/car1", "/truck", "/car2", "/car3"}) edge->callbacks.on_vehicle_seen(ns);
  ASSERT_TRUE(eventually([&] { return fleet.vehicles().size() == 2 && fleet.counters().vehicles_refused == 2; }));
  EXPECT_EQ(fleet.vehicles(), (std::vector<std::string>{"/car1", "/car2"}));  // car3: beyond max
  for (const auto& [ns, first] : first_frame) {
    for (const auto& p : drive.odometry) edge->vehicle(ns)->callbacks.on_odometry(p);
  }
  // Both vehicles' frames interleaved, each vehicle closed-loop.
  for (std::size_t i = 0; i < kFrames; ++i) {
    for (const auto& [ns, first] : first_frame) {
      auto frame = drive.detections[first + i];
      edge->vehicle(ns)->callbacks.on_detections(std::move(frame));
    }
    for (const auto& [ns, first] : first_frame) {
      auto* v = edge->vehicle(ns);
      ASSERT_TRUE(v->waitUntil([&] { return v->statuses.size() >= i + 1; })) << ns << " frame " << i;
    }
  }
  // Right away (the vehicles retire after 2 s of silence): each vehicle's own tf, one
  // map -> odom per pose.
  for (const auto& [ns, first] : first_frame) {
    auto* v = edge->vehicle(ns);
    std::lock_guard<std::mutex> lock(v->mutex);
    EXPECT_EQ(v->transforms.size(), v->poses.size()) << ns;
    EXPECT_EQ(v->transforms.back().child, "odom") << ns;
    // Its own markers: the first at its first pose, then at most 2 Hz by stamps.
    ASSERT_FALSE(v->markers.empty()) << ns;
    EXPECT_EQ(v->markers.front().stamp, v->poses.front().stamp) << ns;
    for (std::size_t k = 1; k < v->markers.size(); ++k)
      EXPECT_GE(v->markers[k].stamp - v->markers[k - 1].stamp, 0.5) << ns;
    EXPECT_EQ(v->markers.front().frame_id, "map") << ns;
  }
  // initialpose of car2 only: its next frame re-initialises its Localizer, car1's goes on.
  service::InitialPoseRequest given;
  given.frame_id = "map";
  given.pose = core::interpolatePose(drive.groundtruth, drive.detections[40 + kFrames].stamp).pose;
  given.covariance = Eigen::Vector3d(0.04, 0.04, 0.0004).asDiagonal();
  edge->vehicle("/car2")->callbacks.on_initial_pose(given);
  for (const auto& [ns, first] : first_frame) {
    auto frame = drive.detections[first + kFrames];
    edge->vehicle(ns)->callbacks.on_detections(std::move(frame));
    auto* v = edge->vehicle(ns);
    ASSERT_TRUE(v->waitUntil([&] { return v->statuses.size() >= kFrames + 1; })) << ns;
  }
  {
    auto* car1 = edge->vehicle("/car1");
    auto* car2 = edge->vehicle("/car2");
    std::lock_guard<std::mutex> l1(car1->mutex), l2(car2->mutex);
    EXPECT_NE(car2->statuses.back().reason.find("Localizer re-initialised"), std::string::npos)
        << car2->statuses.back().reason;
    EXPECT_EQ(car1->statuses.back().reason.find("initialpose"), std::string::npos) << car1->statuses.back().reason;
  }
  EXPECT_EQ(fleet.vehicleStats("/car2")->initial_poses_applied, 1U);
  EXPECT_EQ(fleet.vehicleStats("/car1")->initial_poses_received, 0U);
  for (const auto& [ns, first] : first_frame) {
    SCOPED_TRACE(ns);
    const auto expected = test::referencePoses(drive, config, map->map, kFrames, first);
    ASSERT_FALSE(expected.empty());
    auto* v = edge->vehicle(ns);
    std::lock_guard<std::mutex> lock(v->mutex);
    ASSERT_FALSE(v->poses.empty());
    EXPECT_EQ(v->poses.back().stamp, drive.detections[first + kFrames].stamp);  // the extra frame's
    test::expectSamePoses({v->poses.begin(), v->poses.end() - 1}, expected);
    EXPECT_EQ(fleet.vehicleStats(ns)->frames_processed, kFrames + 1);
    EXPECT_EQ(fleet.vehicleStats(ns)->droppedTotal(), 0U);
  }
  // Silent from now on: both retired after idle_timeout_s, their entities deleted. The
  // housekeeping thread counts a retirement after the vehicle has left vehicles(): wait for
  // both counts too (under TSan the test saw the list empty and 1 retirement counted).
  ASSERT_TRUE(eventually([&] { return fleet.vehicles().empty() && fleet.counters().vehicles_retired >= 2; }));
  EXPECT_EQ(edge->deleted, 2);
  EXPECT_EQ(fleet.counters().vehicles_retired, 2U);
  fleet.stop();
  fs::remove_all(root);
}

// A vehicle whose camera clock is 1 h ahead of its odometry: its frames are dropped at once
// (odometry_not_covered) instead of waiting odometry.wait_ms each, so with one worker the
// other vehicle's frames still run. Before, each such frame held the worker for the wait
// (here 10 min: the good vehicle's frame would not have run within the 20 s below).
TEST(FleetService, FramesFarAheadOfTheirOdometryDoNotHoldAWorker) {
  const fs::path root = fs::temp_directory_path() / ("lanegeo_fleet_skew_" + std::to_string(getpid()));
  const sim::SimulatedDrive drive = sim::simulateScenario("rural", 7);
  service::ServiceConfig config = fleetConfigOver(drive, root);
  config.workers = 1;
  config.odometry.wait_ms = 600000.0;
  FakeFleetEdge* edge = nullptr;
  service::FleetService fleet(config, test::fakeFleetEdgeInto(edge));
  fleet.start();
  for (const char* ns : {"/skew", "/good"}) edge->callbacks.on_vehicle_seen(ns);
  ASSERT_TRUE(eventually([&] { return fleet.vehicles().size() == 2; }));
  for (const char* ns : {"/skew", "/good"}) {
    for (const auto& p : drive.odometry) edge->vehicle(ns)->callbacks.on_odometry(p);
  }
  constexpr std::size_t kSkewed = 3;
  for (std::size_t i = 0; i < kSkewed; ++i) {
    auto frame = drive.detections[i];
    frame.stamp += 3600.0;
    edge->vehicle("/skew")->callbacks.on_detections(std::move(frame));
  }
  auto frame = drive.detections[0];
  edge->vehicle("/good")->callbacks.on_detections(std::move(frame));
  auto* good = edge->vehicle("/good");
  ASSERT_TRUE(good->waitUntil([&] { return good->statuses.size() == 1; }));
  auto* skew = edge->vehicle("/skew");
  ASSERT_TRUE(skew->waitUntil([&] { return skew->statuses.size() == kSkewed; }));
  EXPECT_EQ(fleet.vehicleStats("/skew")->dropped(service::DropReason::OdometryNotCovered), kSkewed);
  {
    std::lock_guard<std::mutex> lock(skew->mutex);
    EXPECT_TRUE(skew->poses.empty());
  }
  EXPECT_EQ(fleet.vehicleStats("/good")->droppedTotal(), 0U);
  fleet.stop();
  fs::remove_all(root);
}

}  // namespace
