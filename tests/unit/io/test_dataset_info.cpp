// dataset.yaml: reading every field, writing and reading back, and each validation error.
#include <gtest/gtest.h>

#include "io_test_util.hpp"
#include "lanegeo/io/dataset_info.hpp"

namespace lanegeo::io {
namespace {

using test::ioErrorMessage;
using test::TempDir;
using test::writeFile;

const char* const kExample = R"(format: lanegeo-dataset/1
name: town-rural-01
map: map.osm
projection:            # how lat/lon in the map become world-frame metres
  type: utm
  origin: {lat: 49.0, lon: 8.4}
odometry: odometry.tum
detections: detections.jsonl
groundtruth: groundtruth.tum   # optional
frame_rate_hz: 10              # informative
)";

TEST(DatasetInfo, ReadsTheFormatDocumentsExample) {
  TempDir dir;
  const DatasetInfo info = readDatasetInfo(writeFile(dir.file("dataset.yaml"), kExample));
  EXPECT_EQ(info.format, "lanegeo-dataset/1");
  EXPECT_EQ(info.name, "town-rural-01");
  EXPECT_EQ(info.map, "map.osm");
  EXPECT_EQ(info.projection.type, Projection::Type::Utm);
  EXPECT_EQ(info.projection.origin.lat_deg, 49.0);
  EXPECT_EQ(info.projection.origin.lon_deg, 8.4);
  EXPECT_EQ(info.odometry, "odometry.tum");
  EXPECT_EQ(info.detections, "detections.jsonl");
  ASSERT_TRUE(info.groundtruth.has_value());
  EXPECT_EQ(*info.groundtruth, "groundtruth.tum");
  EXPECT_EQ(info.frame_rate_hz, 10.0);
}

TEST(DatasetInfo, WritesAndReadsBack) {
  TempDir dir;
  DatasetInfo info;
  info.name = "urban-02";
  info.map = "maps/net.geojson";
  info.projection = {Projection::Type::Local, {48.35000000000001, 11.72}};
  info.frame_rate_hz = 12.5;
  writeDatasetInfo(dir.file("dataset.yaml"), info);
  const DatasetInfo back = readDatasetInfo(dir.file("dataset.yaml"));
  EXPECT_EQ(back.name, "urban-02");
  EXPECT_EQ(back.map, "maps/net.geojson");
  EXPECT_EQ(back.projection.type, Projection::Type::Local);
  EXPECT_EQ(back.projection.origin.lat_deg, 48.35000000000001);  // 17 digits survive
  EXPECT_EQ(back.projection.origin.lon_deg, 11.72);
  EXPECT_FALSE(back.groundtruth.has_value());
  EXPECT_EQ(back.frame_rate_hz, 12.5);
  EXPECT_EQ(back.odometry, "odometry.tum");
}

struct YamlErrorCase {
  std::string name;
  std::string from;  // replaced in kExample ...
  std::string to;    // ... by this
  std::string expected;
};

class DatasetInfoErrors : public ::testing::TestWithParam<YamlErrorCase> {};

TEST_P(DatasetInfoErrors, NameFileKeyAndReason) {
  TempDir dir;
  std::string text = kExample;
  const std::size_t at = text.find(GetParam().from);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, GetParam().from.size(), GetParam().to);
  const std::string path = writeFile(dir.file("dataset.yaml"), text);
  EXPECT_EQ(ioErrorMessage([&] { readDatasetInfo(path); }), path + GetParam().expected);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, DatasetInfoErrors,
    ::testing::Values(
        YamlErrorCase{"WrongFormat", "lanegeo-dataset/1", "lanegeo-dataset/2",
                      ": format: unsupported format 'lanegeo-dataset/2' (expected lanegeo-dataset/1)"},
        YamlErrorCase{"NoName", "name: town-rural-01\n", "", ": name: missing required key"},
        YamlErrorCase{"UnknownProjection", "type: utm", "type: mercator",
                      ": projection.type: unknown projection 'mercator' (expected utm or local)"},
        YamlErrorCase{"UtmWithoutOrigin", "  origin: {lat: 49.0, lon: 8.4}\n", "",
                      ": projection.origin: missing (required for utm)"},
        YamlErrorCase{"BadLat", "lat: 49.0", "lat: north",
                      ": projection.origin.lat: bad number 'north'"},
        YamlErrorCase{"AbsoluteMap", "map: map.osm", "map: /etc/map.osm",
                      ": map: '/etc/map.osm' is an absolute path; dataset files must be relative "
                      "to the dataset directory"},
        YamlErrorCase{"EscapingOdometry", "odometry: odometry.tum", "odometry: ../x/odometry.tum",
                      ": odometry: '../x/odometry.tum' contains '..'; dataset files must stay "
                      "inside the dataset directory"},
        YamlErrorCase{"EscapingGroundTruth", "groundtruth: groundtruth.tum", "groundtruth: a/../../g.tum",
                      ": groundtruth: 'a/../../g.tum' contains '..'; dataset files must stay "
                      "inside the dataset directory"},
        YamlErrorCase{"BadRate", "frame_rate_hz: 10", "frame_rate_hz: 0",
                      ": frame_rate_hz: must be > 0"},
        YamlErrorCase{"DetectionsNotAString", "detections: detections.jsonl", "detections: [a, b]",
                      ": detections: expected a string"},
        YamlErrorCase{"BrokenYaml", "name: town-rural-01", "name: [town",
                      ":3: YAML: end of sequence flow not found"}),
    [](const ::testing::TestParamInfo<YamlErrorCase>& param_info) { return param_info.param.name; });

TEST(DatasetInfo, FileErrors) {
  TempDir dir;
  EXPECT_EQ(ioErrorMessage([&] { readDatasetInfo(dir.file("none.yaml")); }),
            dir.file("none.yaml") + ": cannot open the file");
  const std::string list = writeFile(dir.file("list.yaml"), "- a\n- b\n");
  EXPECT_EQ(ioErrorMessage([&] { readDatasetInfo(list); }), list + ": expected a YAML mapping");
  DatasetInfo info;  // no name
  EXPECT_EQ(ioErrorMessage([&] { writeDatasetInfo(dir.file("w.yaml"), info); }),
            dir.file("w.yaml") + ": name: empty name");
}

}  // namespace
}  // namespace lanegeo::io
