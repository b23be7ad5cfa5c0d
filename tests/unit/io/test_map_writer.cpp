// Map writers: a generated network (markings and lanes) written as OSM XML or GeoJSON loads
// back identically; data that could not load back is refused.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "io_test_util.hpp"
#include "lanegeo/io/map_loader.hpp"
#include "lanegeo/io/map_writer.hpp"

namespace lanegeo::io {
namespace {

using core::MarkingType;
using test::TempDir;

/// A two-lane road along a gentle curve: dashed centre line shared by both lanes, solid
/// edges; lane 1 runs forward and continues into lane 3, lane 2 is two-way.
MapData network() {
  core::Polyline2 left_edge, centre_line, right_edge;
  for (int i = 0; i <= 20; ++i) {
    const double x = 5.0 * i + 0.123456789, bend = 0.002 * x * x;
    left_edge.emplace_back(x, bend + 3.5);
    centre_line.emplace_back(x, bend);
    right_edge.emplace_back(x, bend - 3.5);
  }
  MapData map;
  map.markings.push_back({1001, MarkingType::Dashed, centre_line});
  map.markings.push_back({1002, MarkingType::Solid, left_edge});
  map.markings.push_back({9007199254740993ULL, MarkingType::Solid, right_edge});
  map.markings.push_back({1004, MarkingType::Unknown, {{-1e-7, 7.0}, {3.0, 7.25}}});
  Lane forward;
  forward.id = 1;
  forward.left = centre_line;
  forward.right = right_edge;
  for (std::size_t i = 0; i < centre_line.size(); ++i) {
    forward.centre.push_back((centre_line[i] + right_edge[i]) / 2.0);
  }
  forward.successors = {3, 4};
  Lane two_way;
  two_way.id = 2;
  // Runs in -x, north of the centre line: its left bound is the centre marking reversed, its
  // right bound (two points only) is no marking.
  two_way.left = core::Polyline2(centre_line.rbegin(), centre_line.rend());
  two_way.right = {left_edge.back(), left_edge.front()};
  two_way.centre = {(left_edge.back() + centre_line.back()) / 2.0,
                    (left_edge.front() + centre_line.front()) / 2.0};
  two_way.bidirectional = true;
  map.lanes = {forward, two_way};
  return map;
}

void expectSameLine(const core::Polyline2& a, const core::Polyline2& b, double tol, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (tol == 0.0) {
      EXPECT_EQ(a[i], b[i]) << what << " point " << i;
    } else {
      EXPECT_LT((a[i] - b[i]).norm(), tol) << what << " point " << i;
    }
  }
}

void expectSameMap(const MapData& a, const MapData& b, double tol) {
  ASSERT_EQ(a.markings.size(), b.markings.size());
  for (std::size_t i = 0; i < a.markings.size(); ++i) {
    EXPECT_EQ(a.markings[i].id, b.markings[i].id);
    EXPECT_EQ(a.markings[i].type, b.markings[i].type);
    expectSameLine(a.markings[i].points, b.markings[i].points, tol, "marking " + std::to_string(a.markings[i].id));
  }
  ASSERT_EQ(a.lanes.size(), b.lanes.size());
  for (std::size_t i = 0; i < a.lanes.size(); ++i) {
    const std::string what = "lane " + std::to_string(a.lanes[i].id);
    EXPECT_EQ(a.lanes[i].id, b.lanes[i].id);
    EXPECT_EQ(a.lanes[i].successors, b.lanes[i].successors) << what;
    EXPECT_EQ(a.lanes[i].bidirectional, b.lanes[i].bidirectional) << what;
    expectSameLine(a.lanes[i].left, b.lanes[i].left, tol, what + " left");
    expectSameLine(a.lanes[i].right, b.lanes[i].right, tol, what + " right");
    expectSameLine(a.lanes[i].centre, b.lanes[i].centre, tol, what + " centre");
  }
  EXPECT_TRUE(b.warnings.empty());
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

struct RoundTripCase {
  std::string name;
  std::string file;
  Projection::Type projection;
  double tolerance_m;  // 0: bit-identical
};

class MapWriterRoundTrip : public ::testing::TestWithParam<RoundTripCase> {};

TEST_P(MapWriterRoundTrip, LoadsBackTheSameNetwork) {
  TempDir dir;
  const RoundTripCase& c = GetParam();
  const Projection projection{c.projection, {49.0, 8.4}};
  const std::string path = dir.file(c.file);
  const MapData original = network();
  writeMap(path, original, {projection, MapFormat::Auto});
  MapLoadOptions options;
  options.projection = projection;
  expectSameMap(original, loadMap(path, options), c.tolerance_m);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, MapWriterRoundTrip,
    ::testing::Values(RoundTripCase{"OsmLocal", "net.osm", Projection::Type::Local, 0.0},
                      RoundTripCase{"OsmUtm", "net.osm", Projection::Type::Utm, 1e-6},
                      RoundTripCase{"GeoJsonLocal", "net.geojson", Projection::Type::Local, 0.0},
                      RoundTripCase{"GeoJsonUtm", "net.geojson", Projection::Type::Utm, 1e-6}),
    [](const ::testing::TestParamInfo<RoundTripCase>& param_info) { return param_info.param.name; });

TEST(MapWriter, OsmReusesMarkingWaysAsLaneletBounds) {
  TempDir dir;
  const std::string path = dir.file("net.osm");
  writeMap(path, network(), {});
  const std::string text = slurp(path);
  EXPECT_EQ(count(text, "v='line_thin'"), 4U);
  // Lane 1's bounds are markings, so is lane 2's left (the centre line reversed); lane 2's
  // right (2 points) and both centre lines are virtual ways.
  EXPECT_EQ(count(text, "v='virtual'"), 3U);
  EXPECT_EQ(count(text, "ref='1001' role='left'"), 2U);
  EXPECT_EQ(count(text, "ref='9007199254740993' role='right'"), 1U);
  EXPECT_EQ(count(text, "k='local_x'"), count(text, "<node "));
  EXPECT_EQ(count(text, "k='one_way' v='no'"), 1U);
  EXPECT_EQ(count(text, "k='lanegeo:successors' v='3;4'"), 1U);
}

TEST(MapWriter, RealMapRoundTripsThroughLocalOsm) {
  if (!test::dataDir()) GTEST_SKIP() << "LANEGEO_DATA_DIR (../shared/data) not found";
  MapLoadOptions utm;
  utm.projection = {Projection::Type::Utm, {49.0, 8.4}};
  const MapData karlsruhe =
      loadMap(*test::dataDir() + "/karlsruhe_lanelet2_mapping_example.osm", utm);
  TempDir dir;
  writeMap(dir.file("k.osm"), karlsruhe, {{Projection::Type::Local, {49.0, 8.4}}, MapFormat::Auto});
  MapLoadOptions local;
  local.projection = {Projection::Type::Local, {49.0, 8.4}};
  expectSameMap(karlsruhe, loadMap(dir.file("k.osm"), local), 0.0);
  // Its lat/lon (written for completeness) give the same map under utm, to the micrometre.
  expectSameMap(karlsruhe, loadMap(dir.file("k.osm"), utm), 1e-6);
}

TEST(MapWriter, RefusesWhatCouldNotLoadBack) {
  TempDir dir;
  const std::string path = dir.file("bad.osm");
  MapData duplicate = network();
  duplicate.markings[1].id = 1001;
  EXPECT_CONTAINS(test::ioErrorMessage([&] { writeMap(path, duplicate, {}); }),
                  "bad.osm: marking 1001: duplicate marking id");
  MapData short_line = network();
  short_line.markings[0].points.resize(1);
  EXPECT_CONTAINS(test::ioErrorMessage([&] { writeMap(path, short_line, {}); }),
                  "marking 1001: polyline with fewer than 2 points");
  MapData not_finite = network();
  not_finite.lanes[1].centre[0].x() = std::nan("");
  EXPECT_CONTAINS(test::ioErrorMessage([&] { writeMap(path, not_finite, {}); }),
                  "lane 2 centre: non-finite coordinate");
  MapData lanes_twice = network();
  lanes_twice.lanes[1].id = 1;
  EXPECT_CONTAINS(test::ioErrorMessage([&] { writeMap(path, lanes_twice, {}); }),
                  "lane 1: duplicate lane id");
  EXPECT_CONTAINS(test::ioErrorMessage([&] { writeMap(dir.file("no/such/dir.osm"), network(), {}); }),
                  "cannot open the file for writing");
  EXPECT_CONTAINS(test::ioErrorMessage([&] { writeMap(dir.file("map.shp"), network(), {}); }),
                  "unknown map format '.shp'");
}

}  // namespace
}  // namespace lanegeo::io
