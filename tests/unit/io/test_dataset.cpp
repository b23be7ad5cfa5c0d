// Opening a dataset directory: files resolved inside it, clear errors for the rest.
#include <gtest/gtest.h>

#include <filesystem>

#include "io_test_util.hpp"
#include "lanegeo/io/dataset.hpp"

namespace lanegeo::io {
namespace {

using test::ioErrorMessage;
using test::TempDir;
using test::writeFile;

const char* const kYaml = R"(format: lanegeo-dataset/1
name: tiny
map: map.osm
projection: {type: local, origin: {lat: 49.0, lon: 8.4}}
odometry: odometry.tum
detections: detections.jsonl
groundtruth: groundtruth.tum
)";

void makeDataset(const TempDir& dir, const std::string& yaml = kYaml) {
  writeFile(dir.file("dataset.yaml"), yaml);
  writeFile(dir.file("map.osm"),
            "<osm><node id='1'><tag k='local_x' v='0'/><tag k='local_y' v='0'/></node>"
            "<node id='2'><tag k='local_x' v='4'/><tag k='local_y' v='0'/></node>"
            "<way id='9'><nd ref='1'/><nd ref='2'/><tag k='type' v='line_thin'/></way></osm>");
  writeFile(dir.file("odometry.tum"), "1.0 0 0 0 0 0 0 1\n");
  writeFile(dir.file("groundtruth.tum"), "1.0 0 0 0 0 0 0 1\n");
  writeFile(dir.file("detections.jsonl"), R"({"stamp": 1.0, "markings": []})" "\n");
}

TEST(Dataset, OpensAndResolvesFilesInsideTheDirectory) {
  TempDir dir;
  makeDataset(dir);
  const Dataset dataset = openDataset(dir.path().string());
  EXPECT_EQ(dataset.info.name, "tiny");
  EXPECT_EQ(dataset.map_path, dir.file("map.osm"));
  EXPECT_EQ(dataset.odometry_path, dir.file("odometry.tum"));
  EXPECT_EQ(dataset.detections_path, dir.file("detections.jsonl"));
  ASSERT_TRUE(dataset.groundtruth_path.has_value());
  EXPECT_EQ(*dataset.groundtruth_path, dir.file("groundtruth.tum"));
  const MapData map = loadDatasetMap(dataset);  // with the dataset's (local) projection
  ASSERT_EQ(map.markings.size(), 1U);
  EXPECT_EQ(map.markings[0].points[1], Eigen::Vector2d(4, 0));
  DetectionReader reader = openDetections(dataset);
  DetectionFrame frame;
  EXPECT_TRUE(reader.next(frame));
  EXPECT_EQ(frame.stamp, 1.0);
}

TEST(Dataset, DirectoryErrors) {
  TempDir dir;
  EXPECT_EQ(ioErrorMessage([&] { openDataset(dir.file("absent")); }),
            dir.file("absent") + ": not a dataset directory (does not exist or is not a directory)");
  EXPECT_EQ(ioErrorMessage([&] { openDataset(dir.path().string()); }),
            dir.path().string() + ": no dataset.yaml in the directory");
}

TEST(Dataset, MissingFileIsNamed) {
  TempDir dir;
  makeDataset(dir);
  std::filesystem::remove(dir.file("groundtruth.tum"));
  EXPECT_EQ(ioErrorMessage([&] { openDataset(dir.path().string()); }),
            dir.file("dataset.yaml") + ": groundtruth: file '" + dir.file("groundtruth.tum") +
                "' does not exist or is not a file");
}

TEST(Dataset, MapOfUnknownFormatIsRefused) {
  TempDir dir;
  makeDataset(dir);
  writeFile(dir.file("map.shp"), "");
  std::string yaml = kYaml;
  yaml.replace(yaml.find("map: map.osm"), 12, "map: map.shp");
  writeFile(dir.file("dataset.yaml"), yaml);
  EXPECT_CONTAINS(ioErrorMessage([&] { openDataset(dir.path().string()); }),
                  "dataset.yaml: map: unknown map format '.shp'");
}

TEST(Dataset, EscapesFromTheDirectoryAreRefused) {
  TempDir dir;
  makeDataset(dir);
  std::string yaml = kYaml;
  yaml.replace(yaml.find("map: map.osm"), 12, "map: ../map.osm");
  writeFile(dir.file("dataset.yaml"), yaml);
  EXPECT_CONTAINS(ioErrorMessage([&] { openDataset(dir.path().string()); }),
                  "map: '../map.osm' contains '..'");
  // A symlink that points out of the directory is refused as well.
  TempDir outside;
  writeFile(outside.file("odo.tum"), "1.0 0 0 0 0 0 0 1\n");
  std::filesystem::create_symlink(outside.file("odo.tum"), dir.file("link.tum"));
  yaml = kYaml;
  yaml.replace(yaml.find("odometry: odometry.tum"), 22, "odometry: link.tum");
  writeFile(dir.file("dataset.yaml"), yaml);
  EXPECT_CONTAINS(ioErrorMessage([&] { openDataset(dir.path().string()); }),
                  "odometry: 'link.tum' resolves outside the dataset directory");
}

}  // namespace
}  // namespace lanegeo::io
