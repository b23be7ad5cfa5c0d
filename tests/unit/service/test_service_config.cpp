// Service configuration: defaults, overrides, relative paths, errors naming key and line.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "lanegeo/io/io_error.hpp"
#include "lanegeo/service/service_config.hpp"

namespace {

namespace fs = std::filesystem;

class ServiceConfigTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("lanegeo_service_config_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& text) {
    const auto p = dir_ / "service.yaml";
    std::ofstream(p) << text;
    return p.string();
  }
  std::string errorOf(const std::string& text) {
    try {
      lanegeo::service::loadServiceConfig(write(text));
    } catch (const lanegeo::io::IoError& e) {
      return e.what();
    }
    return "no error";
  }
  fs::path dir_;
};

TEST_F(ServiceConfigTest, SectionsOverrideDefaultsAndRelativePathsFollowTheFile) {
  const auto c = lanegeo::service::loadServiceConfig(write(
      "service:\n  namespace: car7\n  domain_id: 42\n  odometry: {wait_ms: 20}\n"
      "maps:\n  allowed_dirs: [maps, /srv/maps]\n  startup: maps/town.osm\n"
      "  projection: {type: local, origin: {lat: 48.35, lon: 11.72}}\n"
      "localizer:\n  preset: nn\n"));
  EXPECT_EQ(c.ns, "car7");
  EXPECT_EQ(c.domain_id, 42U);
  EXPECT_EQ(c.odometry.wait_ms, 20.0);
  EXPECT_EQ(c.odometry.max_gap_s, 1.0);  // default kept
  ASSERT_EQ(c.maps.allowed_dirs.size(), 2U);
  EXPECT_EQ(c.maps.allowed_dirs[0], (dir_ / "maps").string());
  EXPECT_EQ(c.maps.allowed_dirs[1], "/srv/maps");
  EXPECT_EQ(c.maps.startup, (dir_ / "maps" / "town.osm").string());
  EXPECT_EQ(c.maps.projection.type, lanegeo::io::Projection::Type::Local);
  EXPECT_EQ(c.maps.projection.origin.lat_deg, 48.35);
  EXPECT_EQ(c.localizer.preset, "nn");
}

TEST_F(ServiceConfigTest, ErrorsNameTheKeyAndTheLine) {
  std::string e = errorOf("service:\n  domian_id: 3\n");
  EXPECT_NE(e.find("service.yaml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("service.domian_id"), std::string::npos) << e;
  e = errorOf("service:\n  odometry:\n    wait_ms: -1\n");
  EXPECT_NE(e.find("service.odometry.wait_ms"), std::string::npos) << e;
  EXPECT_NE(e.find("must be >= 0"), std::string::npos) << e;
  e = errorOf("service: {namespace: 'car-7'}\n");
  EXPECT_NE(e.find("service.namespace"), std::string::npos) << e;
  e = errorOf("maps: {projection: {type: mercator}}\n");
  EXPECT_NE(e.find("maps.projection.type"), std::string::npos) << e;
  e = errorOf("mpas: {}\n");
  EXPECT_NE(e.find("unknown section"), std::string::npos) << e;
  e = errorOf("localizer: {dcsac: {search_x_m: fast}}\n");
  EXPECT_NE(e.find("localizer.dcsac.search_x_m"), std::string::npos) << e;
  e = errorOf("service: {domain_id: 300}\n");
  EXPECT_NE(e.find("0..232"), std::string::npos) << e;
  // The convex-relaxation baseline is offline only, by preset or by back-end.
  e = errorOf("localizer: {preset: convex_relaxation}\n");
  EXPECT_NE(e.find("offline baseline"), std::string::npos) << e;
  e = errorOf("localizer:\n  graph: {robust_loss: convex_relaxation}\n");
  EXPECT_NE(e.find("offline baseline"), std::string::npos) << e;
}

TEST_F(ServiceConfigTest, FleetSectionIsOffByDefaultAndChecked) {
  const auto d = lanegeo::service::loadServiceConfig(write("service: {}\n"));
  EXPECT_FALSE(d.fleet.enabled);
  EXPECT_EQ(d.workers, 0U);
  EXPECT_EQ(d.fleet.max_vehicles, 1000U);
  EXPECT_EQ(d.fleet.idle_timeout_s, 30.0);
  EXPECT_EQ(d.fleet.shard_id, "");
  EXPECT_EQ(d.fleet.shard_lease_s, 1.0);
  EXPECT_EQ(d.fleet.join_grace_s, 2.0);
  EXPECT_EQ(d.fleet.snapshot_period_s, 1.0);
  EXPECT_EQ(d.fleet.warm_start_max_age_s, 10.0);
  const auto c = lanegeo::service::loadServiceConfig(write(
      "service:\n  workers: 3\n  fleet:\n    enabled: true\n    vehicles: [car1, /car2]\n"
      "    pattern: \"car[0-9]+\"\n    max_vehicles: 50\n    idle_timeout_s: 5\n    shard_id: shard-a\n"
      "    shard_lease_s: 0.5\n    join_grace_s: 0\n    snapshot_period_s: 0.25\n    warm_start_max_age_s: 3\n"));
  EXPECT_TRUE(c.fleet.enabled);
  EXPECT_EQ(c.workers, 3U);
  EXPECT_EQ(c.fleet.vehicles, (std::vector<std::string>{"car1", "/car2"}));
  EXPECT_EQ(c.fleet.pattern, "car[0-9]+");
  EXPECT_EQ(c.fleet.max_vehicles, 50U);
  EXPECT_EQ(c.fleet.idle_timeout_s, 5.0);
  EXPECT_EQ(c.fleet.shard_id, "shard-a");
  EXPECT_EQ(c.fleet.shard_lease_s, 0.5);
  EXPECT_EQ(c.fleet.join_grace_s, 0.0);
  EXPECT_EQ(c.fleet.snapshot_period_s, 0.25);
  EXPECT_EQ(c.fleet.warm_start_max_age_s, 3.0);
  std::string e = errorOf("service:\n  fleet:\n    pattern: \"car[\"\n");
  EXPECT_NE(e.find("service.fleet.pattern"), std::string::npos) << e;
  EXPECT_NE(e.find("bad regular expression"), std::string::npos) << e;
  // 8000 nested groups overflowed std::regex's recursion (tests/fuzz): refused by length.
  e = errorOf("service:\n  fleet:\n    pattern: \"" + std::string(8000, '(') + std::string(8000, ')') + "\"\n");
  EXPECT_NE(e.find("service.fleet.pattern: at most 256 characters (16000 given)"), std::string::npos) << e;
  EXPECT_EQ(lanegeo::service::loadServiceConfig(write("service:\n  fleet:\n    pattern: \"" + std::string(256, 'a') + "\"\n")).fleet.pattern.size(), 256U);
  e = errorOf("service:\n  fleet:\n    vehicles: [car-1]\n");
  EXPECT_NE(e.find("service.fleet.vehicles"), std::string::npos) << e;
  e = errorOf("service:\n  fleet:\n    idle_timeout_s: 0\n");
  EXPECT_NE(e.find("must be > 0"), std::string::npos) << e;
  e = errorOf("service:\n  fleet:\n    shard_id: \"a b\"\n");
  EXPECT_NE(e.find("service.fleet.shard_id"), std::string::npos) << e;
  e = errorOf("service:\n  fleet:\n    shard_lease_s: 0\n");
  EXPECT_NE(e.find("service.fleet.shard_lease_s"), std::string::npos) << e;
  e = errorOf("service:\n  fleet:\n    enable: true\n");
  EXPECT_NE(e.find("service.fleet.enable"), std::string::npos) << e;
}

TEST_F(ServiceConfigTest, FramesTopicsAndInitialPoseHaveDefaultsAndAreChecked) {
  using lanegeo::service::TfPublish;
  const auto d = lanegeo::service::loadServiceConfig(write("service: {}\n"));
  EXPECT_EQ(d.frames.map, "map");
  EXPECT_EQ(d.frames.odom, "odom");
  EXPECT_EQ(d.frames.base_link, "base_link");
  EXPECT_EQ(d.frames.publish, TfPublish::MapToOdom);
  EXPECT_EQ(d.frame_id, "map");
  EXPECT_EQ(d.node_name, "lanegeo_service");
  EXPECT_EQ(d.topics.odometry, "odometry");
  EXPECT_EQ(d.topics.diagnostics, "/diagnostics");
  EXPECT_EQ(d.topics.tf, "");
  EXPECT_EQ(d.initial_pose.sigmas, 3.0);
  const auto c = lanegeo::service::loadServiceConfig(write(
      "service:\n  node_name: loc\n  frames: {map: world, odom: odom_gnss, base_link: car, publish: map_to_base_link}\n"
      "  topics: {odometry: /gnss/odom, lane_markings: ~/markings, tf: tf, status: status}\n"
      "  initial_pose: {search_sigmas: 2, max_search_m: 5}\n"));
  EXPECT_EQ(c.node_name, "loc");
  EXPECT_EQ(c.frames.map, "world");
  EXPECT_EQ(c.frame_id, "world");  // the poses' frame follows the map frame
  EXPECT_EQ(c.frames.base_link, "car");
  EXPECT_EQ(c.frames.publish, TfPublish::MapToBaseLink);
  EXPECT_EQ(c.topics.odometry, "/gnss/odom");
  EXPECT_EQ(c.topics.lane_markings, "~/markings");
  EXPECT_EQ(c.topics.status, "status");
  EXPECT_EQ(c.topics.tf, "tf");
  EXPECT_EQ(c.initial_pose.sigmas, 2.0);
  EXPECT_EQ(c.initial_pose.max_translation_m, 5.0);
  EXPECT_EQ(lanegeo::service::loadServiceConfig(write("service: {frame_id: world}\n")).frames.map, "world");
  EXPECT_EQ(lanegeo::service::loadServiceConfig(write("service: {frames: {publish: 'off'}}\n")).frames.publish,
            TfPublish::Off);
  std::string e = errorOf("service:\n  frames: {publish: map_to_world}\n");
  EXPECT_NE(e.find("service.frames.publish"), std::string::npos) << e;
  e = errorOf("service:\n  frames: {odom: map}\n");
  EXPECT_NE(e.find("three different frames"), std::string::npos) << e;
  e = errorOf("service:\n  frames: {base_link: /base_link}\n");
  EXPECT_NE(e.find("service.frames.base_link"), std::string::npos) << e;
  e = errorOf("service:\n  frame_id: a\n  frames: {map: b}\n");
  EXPECT_NE(e.find("differs from service.frame_id"), std::string::npos) << e;
  e = errorOf("service:\n  topics:\n    odometry: gnss//odom\n");
  EXPECT_NE(e.find("service.yaml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("service.topics.odometry"), std::string::npos) << e;
  e = errorOf("service:\n  topics: {odom: x}\n");
  EXPECT_NE(e.find("service.topics.odom"), std::string::npos) << e;
  e = errorOf("service: {node_name: 'my-node'}\n");
  EXPECT_NE(e.find("service.node_name"), std::string::npos) << e;
  e = errorOf("service: {initial_pose: {min_search_m: 3, max_search_m: 2}}\n");
  EXPECT_NE(e.find("initial_pose.max_search_m"), std::string::npos) << e;
}

TEST_F(ServiceConfigTest, ShippedConfigLoadsWithTheDefaultsOfTheRosInterface) {
  const char* src = std::getenv("LANEGEO_SOURCE_DIR");
  ASSERT_NE(src, nullptr);
  const auto c = lanegeo::service::loadServiceConfig(std::string(src) + "/config/lanegeo.yaml");
  const lanegeo::service::ServiceConfig d;
  EXPECT_EQ(c.frames.map, d.frames.map);
  EXPECT_EQ(c.frames.odom, d.frames.odom);
  EXPECT_EQ(c.frames.base_link, d.frames.base_link);
  EXPECT_EQ(c.frames.publish, d.frames.publish);
  EXPECT_EQ(c.node_name, d.node_name);
  EXPECT_EQ(c.topics.odometry, d.topics.odometry);
  EXPECT_EQ(c.topics.lane_markings, d.topics.lane_markings);
  EXPECT_EQ(c.topics.georeferenced_pose, d.topics.georeferenced_pose);
  EXPECT_EQ(c.topics.status, d.topics.status);
  EXPECT_EQ(c.topics.diagnostics, d.topics.diagnostics);
  EXPECT_EQ(c.topics.load_map, d.topics.load_map);
  EXPECT_EQ(c.topics.tf, d.topics.tf);
  EXPECT_EQ(c.topics.initialpose, d.topics.initialpose);
  EXPECT_EQ(c.initial_pose.sigmas, d.initial_pose.sigmas);
  EXPECT_EQ(c.initial_pose.min_translation_m, d.initial_pose.min_translation_m);
  EXPECT_EQ(c.initial_pose.max_translation_m, d.initial_pose.max_translation_m);
  EXPECT_EQ(c.initial_pose.min_yaw_rad, d.initial_pose.min_yaw_rad);
  EXPECT_EQ(c.initial_pose.max_yaw_rad, d.initial_pose.max_yaw_rad);
  EXPECT_EQ(c.topics.markers, d.topics.markers);
  EXPECT_EQ(c.markers.enabled, d.markers.enabled);
  EXPECT_EQ(c.markers.max_rate_hz, d.markers.max_rate_hz);
  EXPECT_EQ(c.markers.map_radius_m, d.markers.map_radius_m);
}

TEST_F(ServiceConfigTest, MarkersAreOffByDefaultAndAtMostTwoHertz) {
  const auto d = lanegeo::service::loadServiceConfig(write("service: {}\n"));
  EXPECT_FALSE(d.markers.enabled);
  EXPECT_EQ(d.markers.max_rate_hz, 2.0);
  EXPECT_EQ(d.markers.map_radius_m, 50.0);
  EXPECT_EQ(d.topics.markers, "lanegeo/markers");
  const auto c = lanegeo::service::loadServiceConfig(write(
      "service:\n  markers: {enabled: true, max_rate_hz: 0.5, map_radius_m: 30}\n  topics: {markers: /viz/lanegeo}\n"));
  EXPECT_TRUE(c.markers.enabled);
  EXPECT_EQ(c.markers.max_rate_hz, 0.5);
  EXPECT_EQ(c.markers.map_radius_m, 30.0);
  EXPECT_EQ(c.topics.markers, "/viz/lanegeo");
  std::string e = errorOf("service:\n  markers: {max_rate_hz: 5}\n");
  EXPECT_NE(e.find("service.markers.max_rate_hz"), std::string::npos) << e;
  EXPECT_NE(e.find("(0, 2]"), std::string::npos) << e;
  e = errorOf("service:\n  markers: {map_radius_m: 0}\n");
  EXPECT_NE(e.find("service.markers.map_radius_m"), std::string::npos) << e;
  e = errorOf("service:\n  markers: {rate: 1}\n");
  EXPECT_NE(e.find("service.markers.rate"), std::string::npos) << e;
}

TEST_F(ServiceConfigTest, LoadMapLimitsHaveDefaultsAndAreChecked) {
  const auto c = lanegeo::service::loadServiceConfig(
      write("maps: {max_points: 1000, max_requests_per_s: 0.5, request_burst: 1, max_pending_loads: 3}\n"));
  EXPECT_EQ(c.maps.max_points, 1000U);
  EXPECT_EQ(c.maps.max_requests_per_s, 0.5);
  EXPECT_EQ(c.maps.request_burst, 1U);
  EXPECT_EQ(c.maps.max_pending_loads, 3U);
  const char* src = std::getenv("LANEGEO_SOURCE_DIR");
  ASSERT_NE(src, nullptr);
  const auto shipped = lanegeo::service::loadServiceConfig(std::string(src) + "/config/lanegeo.yaml");
  const lanegeo::service::MapsConfig d;
  EXPECT_EQ(shipped.maps.max_points, d.max_points);
  EXPECT_EQ(shipped.maps.max_requests_per_s, d.max_requests_per_s);
  EXPECT_EQ(shipped.maps.request_burst, d.request_burst);
  EXPECT_EQ(shipped.maps.max_pending_loads, d.max_pending_loads);
  for (const char* bad : {"max_points: 0", "max_requests_per_s: 0", "request_burst: 0", "max_pending_loads: 0"}) {
    const std::string e = errorOf(std::string("maps: {") + bad + "}\n");
    const std::string key = std::string("maps.") + std::string(bad).substr(0, std::string(bad).find(':'));
    EXPECT_NE(e.find(key), std::string::npos) << e;
  }
}

TEST_F(ServiceConfigTest, MissingFileIsAnError) {
  EXPECT_THROW(lanegeo::service::loadServiceConfig((dir_ / "none.yaml").string()), lanegeo::io::IoError);
}

}  // namespace
