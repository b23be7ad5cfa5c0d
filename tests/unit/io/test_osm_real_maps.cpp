// OSM XML loading of the shared real maps, checked against the figures in their README.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "io_test_util.hpp"
#include "lanegeo/io/map_loader.hpp"

namespace lanegeo::io {
namespace {

using core::MarkingType;
using test::ioErrorMessage;
using test::TempDir;
using test::writeFile;

double length(const core::Polyline2& line) {
  double total = 0.0;
  for (std::size_t i = 1; i < line.size(); ++i) total += (line[i] - line[i - 1]).norm();
  return total;
}

struct Extent {
  Eigen::Vector2d min{1e18, 1e18}, max{-1e18, -1e18};
};

Extent markingExtent(const MapData& map) {
  Extent e;
  for (const auto& m : map.markings) {
    for (const auto& p : m.points) {
      e.min = e.min.cwiseMin(p);
      e.max = e.max.cwiseMax(p);
    }
  }
  return e;
}

std::map<MarkingType, double> lengthByType(const MapData& map) {
  std::map<MarkingType, double> out;
  for (const auto& m : map.markings) out[m.type] += length(m.points);
  return out;
}

MapData loadShared(const std::string& name, double lat, double lon, MapLoadOptions options = {}) {
  options.projection = {Projection::Type::Utm, {lat, lon}};
  return loadMap(*test::dataDir() + "/" + name, options);
}

#define REQUIRE_DATA()                                                              \
  if (!test::dataDir()) GTEST_SKIP() << "LANEGEO_DATA_DIR (../shared/data) not found; " \
                                        "the real-map tests need the shared maps"

TEST(OsmMapLoader, KarlsruheMatchesReadmeFigures) {
  REQUIRE_DATA();
  const MapData map = loadShared("karlsruhe_lanelet2_mapping_example.osm", 49.0, 8.4);
  EXPECT_EQ(map.markings.size(), 187U);  // README: 187 ways typed line_thin / line_thick
  EXPECT_TRUE(map.warnings.empty());
  const auto by_type = lengthByType(map);
  // README: dashed 2.99 km, solid 1.09 km, solid_dashed 0.02 + dashed_solid 0.01 km (-> Solid
  // by the default mixed-double-line rule), unknown 0.03 km; total 4.14 km (rounded: ±6 m).
  EXPECT_NEAR(by_type.at(MarkingType::Dashed), 2990.0, 6.0);
  EXPECT_NEAR(by_type.at(MarkingType::Solid), 1090.0 + 20.0 + 10.0, 16.0);
  EXPECT_NEAR(by_type.at(MarkingType::Unknown), 30.0, 6.0);
  double total = 0.0;
  for (const auto& [type, metres] : by_type) total += metres;
  EXPECT_NEAR(total, 4140.0, 6.0);
  const Extent e = markingExtent(map);
  EXPECT_NEAR(e.max.x() - e.min.x(), 3357.0, 0.6);  // README: 3357 m x 779 m
  EXPECT_NEAR(e.max.y() - e.min.y(), 779.0, 0.6);
  // README: 345 drivable lanelets, 77 of them two-way.
  EXPECT_EQ(map.lanes.size(), 345U);
  EXPECT_EQ(std::count_if(map.lanes.begin(), map.lanes.end(),
                          [](const Lane& l) { return l.bidirectional; }),
            77);
}

TEST(OsmMapLoader, KarlsruheMixedDoubleLinesFollowTheOption) {
  REQUIRE_DATA();
  MapLoadOptions options;
  options.mixed_double_line_type = MarkingType::Dashed;
  const auto by_type =
      lengthByType(loadShared("karlsruhe_lanelet2_mapping_example.osm", 49.0, 8.4, options));
  EXPECT_NEAR(by_type.at(MarkingType::Dashed), 2990.0 + 30.0, 16.0);
  EXPECT_NEAR(by_type.at(MarkingType::Solid), 1090.0, 6.0);
}

TEST(OsmMapLoader, KarlsruheUntaggedWayOnlyWhenAsked) {
  REQUIRE_DATA();
  MapLoadOptions options;
  options.untagged_ways_as_unknown = true;
  const MapData map = loadShared("karlsruhe_lanelet2_mapping_example.osm", 49.0, 8.4, options);
  // README: one untagged way (44218); it has no nodes, so it is skipped with a warning.
  EXPECT_EQ(map.markings.size(), 187U);
  ASSERT_EQ(map.warnings.size(), 1U);
  EXPECT_CONTAINS(map.warnings[0], "way 44218: marking with fewer than 2 nodes skipped");
}

TEST(OsmMapLoader, DarmstadtMatchesReadmeFigures) {
  REQUIRE_DATA();
  const MapData map = loadShared("darmstadt_junction.osm", 49.869, 8.659);
  EXPECT_EQ(map.markings.size(), 47U);
  const auto by_type = lengthByType(map);
  EXPECT_NEAR(by_type.at(MarkingType::Dashed), 170.0, 6.0);
  EXPECT_NEAR(by_type.at(MarkingType::Solid), 200.0, 6.0);
  EXPECT_EQ(by_type.count(MarkingType::Unknown), 0U);
  const Extent e = markingExtent(map);
  EXPECT_NEAR(e.max.x() - e.min.x(), 112.0, 0.6);
  EXPECT_NEAR(e.max.y() - e.min.y(), 13.0, 0.6);
  EXPECT_EQ(map.lanes.size(), 58U);
  EXPECT_TRUE(std::none_of(map.lanes.begin(), map.lanes.end(),
                           [](const Lane& l) { return l.bidirectional; }));
}

TEST(OsmMapLoader, A9ProjectsBackToCommonRoadCoordinates) {
  REQUIRE_DATA();
  const MapData map = loadShared("a9_motorway_commonroad.osm", 48.35, 11.72);
  EXPECT_EQ(map.markings.size(), 42U);
  const auto by_type = lengthByType(map);
  EXPECT_NEAR(by_type.at(MarkingType::Dashed), 8390.0, 6.0);
  EXPECT_NEAR(by_type.at(MarkingType::Solid), 5130.0, 6.0);
  // README: CommonRoad x -301..1988 m, y -5939..-5828 m (rounded to the metre).
  const Extent e = markingExtent(map);
  EXPECT_NEAR(e.min.x(), -301.0, 1.0);
  EXPECT_NEAR(e.max.x(), 1988.0, 1.0);
  EXPECT_NEAR(e.min.y(), -5939.0, 1.0);
  EXPECT_NEAR(e.max.y(), -5828.0, 1.0);
  EXPECT_EQ(map.lanes.size(), 32U);
  // The CommonRoad source stores x/y with at most 5 decimals and the OSM lat/lon with 11
  // (~1 um). Only a projection that reproduces the CommonRoad plane to the micrometre puts the
  // coordinates back on that 1e-5 m grid; shifting the origin by 1e-9 deg (0.07 mm) leaves
  // ~1 % of them on it (measured), so this bounds the error far below the 1 mm asked for.
  std::size_t on_grid = 0, total = 0;
  for (const auto& m : map.markings) {
    for (const auto& p : m.points) {
      for (const double v : {p.x(), p.y()}) {
        ++total;
        if (std::abs(v * 1e5 - std::round(v * 1e5)) < 0.2) ++on_grid;  // within 2 um
      }
    }
  }
  EXPECT_EQ(total, 692U);
  EXPECT_GE(static_cast<double>(on_grid), 0.95 * static_cast<double>(total));
  EXPECT_EQ(map.lanes.size(), 32U);
  // One carriageway, all lanes driven in +x (east); consecutive lanelets chain up.
  for (const Lane& lane : map.lanes) {
    EXPECT_GT(lane.centre.back().x(), lane.centre.front().x()) << "lane " << lane.id;
  }
  EXPECT_TRUE(std::any_of(map.lanes.begin(), map.lanes.end(),
                          [](const Lane& l) { return !l.successors.empty(); }));
}

}  // namespace
}  // namespace lanegeo::io
