// Drives over the shared Lanelet2 maps (lib/io loads them): the simulator copes with real,
// partly disconnected lane graphs.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "lanegeo/io/map_loader.hpp"
#include "lanegeo/sim/drive_simulator.hpp"
#include "lanegeo/sim/odometry_model.hpp"

namespace lanegeo::sim {
namespace {

std::string dataFile(const std::string& name) {
  // LANEGEO_DATA_DIR, else ../shared/data relative to the source dir (ctest sets both).
  if (const char* dir = std::getenv("LANEGEO_DATA_DIR")) return std::string(dir) + "/" + name;
  const char* src = std::getenv("LANEGEO_SOURCE_DIR");
  return std::string(src ? src : ".") + "/../shared/data/" + name;
}

io::MapData loadOrSkip(const std::string& file, double lat, double lon, bool& ok) {
  ok = false;
  const std::string path = dataFile(file);
  if (!std::ifstream(path).good()) return {};
  io::MapLoadOptions o;
  o.projection = {io::Projection::Type::Utm, {lat, lon}};
  io::MapData map = io::loadMap(path, o);
  ok = true;
  return map;
}

TEST(MapDrives, KarlsruheLaneletsGiveAContinuousDrive) {
  bool ok = false;
  const io::MapData map = loadOrSkip("karlsruhe_lanelet2_mapping_example.osm", 49.0, 8.4, ok);
  if (!ok) GTEST_SKIP() << "shared map not found: " << dataFile("karlsruhe_lanelet2_mapping_example.osm");
  ASSERT_FALSE(map.lanes.empty());
  DriveConfig c;
  c.route.length_km = 2.0;
  const SimulatedDrive d = simulateDrive(map, c, 1);
  if (d.stopped_early) {
    ASSERT_FALSE(d.warnings.empty());  // said why
  } else {
    EXPECT_DOUBLE_EQ(d.driven_length_m, 2000.0);
  }
  ASSERT_GT(d.groundtruth.size(), 100U);
  double max_step = 0.0;
  for (std::size_t i = 1; i < d.groundtruth.size(); ++i) {
    max_step = std::max(max_step, (d.groundtruth[i].pose.translation() - d.groundtruth[i - 1].pose.translation()).norm());
  }
  EXPECT_LT(max_step, c.speed.default_speed_limit_mps * 0.1 + 0.05);  // no jumps
  std::size_t with_markings = 0;
  for (const auto& f : d.detections) with_markings += f.markings.empty() ? 0 : 1;
  EXPECT_GT(with_markings, d.detections.size() / 2);
}

TEST(MapDrives, A9MotorwayDriveWithMotorwayDashes) {
  bool ok = false;
  const io::MapData map = loadOrSkip("a9_motorway_commonroad.osm", 48.35, 11.72, ok);
  if (!ok) GTEST_SKIP() << "shared map not found: " << dataFile("a9_motorway_commonroad.osm");
  DriveConfig c;
  c.route.length_km = 2.0;
  c.speed.default_speed_limit_mps = 120.0 / 3.6;
  c.dash_patterns.fallback = kMotorwayDashes;
  const SimulatedDrive d = simulateDrive(map, c, 2);
  ASSERT_GT(d.groundtruth.size(), 100U);
  EXPECT_GT(d.driven_length_m, 1000.0);
  const double ate = positionRmse(d.groundtruth, d.odometry);
  EXPECT_GT(ate, 0.5);
  EXPECT_LT(ate, 8.0);
}

}  // namespace
}  // namespace lanegeo::sim
