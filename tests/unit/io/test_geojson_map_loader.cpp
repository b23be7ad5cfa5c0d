// GeoJSON loading: LineString / MultiLineString markings, lanelet features, lon/lat or local
// coordinates, and the error paths.
#include <gtest/gtest.h>

#include "io_test_util.hpp"
#include "lanegeo/io/map_loader.hpp"

namespace lanegeo::io {
namespace {

using core::MarkingType;
using test::ioErrorMessage;
using test::TempDir;
using test::writeFile;

MapLoadOptions local() {
  MapLoadOptions options;
  options.projection.type = Projection::Type::Local;
  return options;
}

std::string collection(const std::string& features) {
  return R"({"type": "FeatureCollection", "features": [)" + features + "]}";
}

TEST(GeoJsonMapLoader, ReadsMarkingsWithTypesAndIds) {
  TempDir dir;
  const std::string path = writeFile(dir.file("m.geojson"), collection(R"(
    {"type": "Feature", "id": 7, "properties": {"type": "line_thin", "subtype": "dashed"},
     "geometry": {"type": "LineString", "coordinates": [[0, 0], [10, 0.5, 3.0]]}},
    {"type": "Feature", "properties": {"subtype": "solid_solid"},
     "geometry": {"type": "MultiLineString", "coordinates": [[[0, 3], [10, 3]], [[0, 4], [5, 4]]]}},
    {"type": "Feature", "id": 9, "properties": {"type": "curbstone"},
     "geometry": {"type": "LineString", "coordinates": [[0, 9], [10, 9]]}},
    {"type": "Feature", "id": 12, "properties": null,
     "geometry": {"type": "LineString", "coordinates": [[0, 6], [10, 6]]}},
    {"type": "Feature", "id": 13, "geometry": {"type": "Point", "coordinates": [1, 2]}})"));
  const MapData map = loadMap(path, local());
  ASSERT_EQ(map.markings.size(), 4U);  // no curbstone, no point
  EXPECT_EQ(map.markings[0].id, 7U);
  EXPECT_EQ(map.markings[0].type, MarkingType::Dashed);
  EXPECT_EQ(map.markings[0].points[1], Eigen::Vector2d(10, 0.5));  // altitude ignored
  // The MultiLineString's two lines get fresh ids above every id in the file (max 12).
  EXPECT_EQ(map.markings[1].type, MarkingType::Solid);
  EXPECT_EQ(map.markings[1].id, 13U);
  EXPECT_EQ(map.markings[2].id, 14U);
  EXPECT_EQ(map.markings[2].points[1], Eigen::Vector2d(5, 4));
  EXPECT_EQ(map.markings[3].id, 12U);
  EXPECT_EQ(map.markings[3].type, MarkingType::Unknown);  // no type/subtype: unknown marking
  ASSERT_EQ(map.warnings.size(), 1U);
  EXPECT_CONTAINS(map.warnings[0], "features[4]: no LineString/MultiLineString geometry");
}

TEST(GeoJsonMapLoader, LonLatIsProjectedWithTheOrigin) {
  TempDir dir;
  const std::string path = writeFile(dir.file("ll.json"), collection(R"(
    {"type": "Feature", "geometry": {"type": "LineString",
     "coordinates": [[8.4, 49.0], [8.4, 49.001]]}})"));
  MapLoadOptions options;
  options.projection = {Projection::Type::Utm, {49.0, 8.4}};
  const MapData map = loadMap(path, options);
  ASSERT_EQ(map.markings.size(), 1U);
  EXPECT_EQ(map.markings[0].points[0], Eigen::Vector2d(0, 0));
  const Eigen::Vector2d expected = UtmProjector({49.0, 8.4}).forward({49.001, 8.4});
  EXPECT_EQ(map.markings[0].points[1], expected);
  EXPECT_NEAR(map.markings[0].points[1].norm(), 111.2, 0.2);  // 0.001 deg of latitude
}

TEST(GeoJsonMapLoader, LaneletFeaturesBecomeLanes) {
  TempDir dir;
  const std::string path = writeFile(dir.file("lanes.geojson"), collection(R"(
    {"type": "Feature", "id": 1, "properties": {"type": "lanelet", "subtype": "road", "one_way": "no"},
     "geometry": {"type": "MultiLineString", "coordinates": [[[0, 3], [10, 3]], [[0, 0], [10, 0]]]}},
    {"type": "Feature", "id": 2, "properties": {"type": "lanelet", "subtype": "highway", "successors": [5]},
     "geometry": {"type": "MultiLineString",
                  "coordinates": [[[10, 3], [20, 3]], [[10, 0], [20, 0]], [[10, 1.5], [20, 1.5]]]}},
    {"type": "Feature", "id": 3, "properties": {"type": "lanelet", "subtype": "walkway"},
     "geometry": {"type": "MultiLineString", "coordinates": [[[0, 9], [1, 9]], [[0, 8], [1, 8]]]}})"));
  const MapData map = loadMap(path, local());
  EXPECT_TRUE(map.markings.empty());
  ASSERT_EQ(map.lanes.size(), 2U);
  EXPECT_TRUE(map.lanes[0].bidirectional);
  EXPECT_EQ(map.lanes[0].successors, std::vector<std::uint64_t>{2});  // geometric match
  EXPECT_EQ(map.lanes[0].centre.size(), 11U);
  EXPECT_EQ(map.lanes[1].successors, std::vector<std::uint64_t>{5});  // given explicitly
  EXPECT_EQ(map.lanes[1].centre, (core::Polyline2{{10, 1.5}, {20, 1.5}}));
}

struct GeoJsonErrorCase {
  std::string name;
  std::string text;
  std::string expected;
};

class GeoJsonMapLoaderErrors : public ::testing::TestWithParam<GeoJsonErrorCase> {};

TEST_P(GeoJsonMapLoaderErrors, NameFileElementAndReason) {
  TempDir dir;
  const std::string path = writeFile(dir.file("bad.geojson"), GetParam().text);
  const std::string message = ioErrorMessage([&] { loadMap(path, local()); });
  EXPECT_CONTAINS(message, path + ": ");
  EXPECT_CONTAINS(message, GetParam().expected);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, GeoJsonMapLoaderErrors,
    ::testing::Values(
        GeoJsonErrorCase{"Truncated", R"({"type": "FeatureCollection", "features": [{"type": )",
                         "JSON: [json.exception.parse_error.101] parse error at line 1"},
        GeoJsonErrorCase{"NotACollection", R"({"type": "Feature"})",
                         "expected a FeatureCollection with a features array"},
        GeoJsonErrorCase{"NotAFeature", collection(R"({"type": "Point"})"),
                         "features[0]: expected a Feature object"},
        GeoJsonErrorCase{"BadPosition",
                         collection(R"({"type": "Feature", "geometry": {"type": "LineString",
                                        "coordinates": [[0, 0], [1, "2"]]}})"),
                         "features[0].geometry.coordinates[1]: expected [x, y] numbers"},
        GeoJsonErrorCase{"NoCoordinates",
                         collection(R"({"type": "Feature", "geometry": {"type": "LineString"}})"),
                         "features[0].geometry: geometry without coordinates"},
        GeoJsonErrorCase{"BadId",
                         collection(R"({"type": "Feature", "id": 1.5, "geometry": {"type": "LineString",
                                        "coordinates": [[0, 0], [1, 2]]}})"),
                         "features[0].id: expected an integer id"},
        GeoJsonErrorCase{"BadTypeProperty",
                         collection(R"({"type": "Feature", "properties": {"type": 3}, "geometry":
                                        {"type": "LineString", "coordinates": [[0, 0], [1, 2]]}})"),
                         "features[0].properties.type: expected a string"},
        GeoJsonErrorCase{"LaneletWithOneLine",
                         collection(R"({"type": "Feature", "id": 4, "properties": {"type": "lanelet",
                                        "subtype": "road"}, "geometry": {"type": "MultiLineString",
                                        "coordinates": [[[0, 0], [1, 0]]]}})"),
                         "features[0].geometry: a lanelet needs [left, right(, centre)]"}),
    [](const ::testing::TestParamInfo<GeoJsonErrorCase>& param_info) { return param_info.param.name; });

TEST(GeoJsonMapLoader, LonLatOutOfRangeIsAnError) {
  TempDir dir;
  const std::string path = writeFile(dir.file("range.geojson"), collection(R"(
    {"type": "Feature", "geometry": {"type": "LineString", "coordinates": [[8.4, 49], [8.4, 91]]}})"));
  MapLoadOptions options;
  options.projection = {Projection::Type::Utm, {49.0, 8.4}};
  EXPECT_CONTAINS(ioErrorMessage([&] { loadMap(path, options); }),
                  "features[0].geometry.coordinates[1]: lat/lon out of range");
}

TEST(GeoJsonMapLoader, NonStringGeometryTypeIsAnError) {
  // fuzz_geojson_map: an array as the geometry's "type" escaped as nlohmann's type_error.
  TempDir dir;
  const std::string path = writeFile(dir.file("type.geojson"), collection(R"(
    {"type": "Feature", "geometry": {"type": [1, 2], "coordinates": [[0, 0], [1, 0]]}})"));
  EXPECT_CONTAINS(ioErrorMessage([&] { loadMap(path, local()); }), "features[0].geometry.type: expected a string");
}

}  // namespace
}  // namespace lanegeo::io
