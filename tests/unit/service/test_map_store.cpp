// load_map path policy (allowed dirs after resolving `..` and symlinks, size limit) and
// result codes, on files this test writes to a temporary directory.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "lanegeo/service/map_store.hpp"

namespace {

namespace fs = std::filesystem;
using lanegeo::service::MapLoadResult;

class MapStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("lanegeo_map_store_" + std::to_string(getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "maps");
    fs::create_directories(root_ / "private");
    write(root_ / "private" / "secret.osm", kMap);
    write(root_ / "maps" / "good.osm", kMap);
    write(root_ / "maps" / "broken.osm", "<osm><node id='1' lat='49.0' lon='8.4'/><way id='2'>");
    fs::create_symlink(root_ / "private" / "secret.osm", root_ / "maps" / "link.osm");
    maps_.allowed_dirs = {(root_ / "maps").string()};
    maps_.max_file_mb = 1.0;
    maps_.projection.type = lanegeo::io::Projection::Type::Utm;
    maps_.projection.origin = {49.0, 8.4};
  }
  void TearDown() override { fs::remove_all(root_); }
  static void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }
  lanegeo::service::MapLoadOutcome load(const std::string& url) {
    lanegeo::service::MapRequest r;
    r.url = url;
    return lanegeo::service::loadMap(r, maps_, {});
  }

  // Two 10 m solid lines, 3.5 m apart (hand-made Lanelet2-style OSM).
  static constexpr const char* kMap = R"(<?xml version="1.0"?>
<osm version="0.6">
  <node id="1" lat="49.0" lon="8.4"/><node id="2" lat="49.0" lon="8.400137"/>
  <node id="3" lat="49.0000315" lon="8.4"/><node id="4" lat="49.0000315" lon="8.400137"/>
  <way id="10"><nd ref="1"/><nd ref="2"/><tag k="type" v="line_thin"/><tag k="subtype" v="solid"/></way>
  <way id="11"><nd ref="3"/><nd ref="4"/><tag k="type" v="line_thin"/><tag k="subtype" v="solid"/></way>
</osm>
)";
  fs::path root_;
  lanegeo::service::MapsConfig maps_;
};

TEST_F(MapStoreTest, LoadsAMapInsideTheAllowedDirectory) {
  const auto out = load((root_ / "maps" / "good.osm").string());
  ASSERT_EQ(out.result, MapLoadResult::Success) << out.message;
  EXPECT_EQ(out.map->markings, 2U);
  EXPECT_NEAR(out.map->length_m, 20.0, 0.1);  // 0.000137° lon at 49° N ≈ 10.0 m each
  EXPECT_EQ(load("file://" + (root_ / "maps" / "good.osm").string()).result, MapLoadResult::Success);
}

TEST_F(MapStoreTest, EscapesThroughDotDotOrASymlinkAreDenied) {
  const auto dotdot = load((root_ / "maps" / ".." / "private" / "secret.osm").string());
  EXPECT_EQ(dotdot.result, MapLoadResult::PermissionDenied) << dotdot.message;
  const auto link = load((root_ / "maps" / "link.osm").string());
  EXPECT_EQ(link.result, MapLoadResult::PermissionDenied) << link.message;
  EXPECT_NE(link.message.find("outside maps.allowed_dirs"), std::string::npos);
}

TEST_F(MapStoreTest, EachFailureHasItsCode) {
  EXPECT_EQ(load((root_ / "maps" / "missing.osm").string()).result, MapLoadResult::MapDoesNotExist);
  const auto broken = load((root_ / "maps" / "broken.osm").string());
  EXPECT_EQ(broken.result, MapLoadResult::InvalidMapData);
  EXPECT_NE(broken.message.find("broken.osm"), std::string::npos) << broken.message;
  EXPECT_EQ(load("http://example.invalid/map.osm").result, MapLoadResult::UndefinedFailure);
  write(root_ / "maps" / "big.osm", std::string(1200000, ' '));
  const auto big = load((root_ / "maps" / "big.osm").string());
  EXPECT_EQ(big.result, MapLoadResult::PermissionDenied);
  EXPECT_NE(big.message.find("max_file_mb"), std::string::npos) << big.message;
}

// Each ~10.0 m line resampled every 1 m: the samples at 0, 1, ..., 10 m (or 0..9 m and the
// end point, should the projected length be a little under 10 m): 11 points, 22 in all.
TEST_F(MapStoreTest, AMapOfMoreThanMaxPointsIsRefusedBeforeItIsBuilt) {
  maps_.max_points = 22;
  const auto fits = load((root_ / "maps" / "good.osm").string());
  ASSERT_EQ(fits.result, MapLoadResult::Success) << fits.message;
  EXPECT_EQ(fits.map->map->points().size(), 22U);
  maps_.max_points = 21;
  const auto over = load((root_ / "maps" / "good.osm").string());
  EXPECT_EQ(over.result, MapLoadResult::InvalidMapData);
  EXPECT_EQ(over.map, nullptr);
  EXPECT_NE(over.message.find("2 markings would make 22 DA-LMR points, above maps.max_points = 21"),
            std::string::npos)
      << over.message;
}

TEST_F(MapStoreTest, NoAllowedDirectoryMeansNoLoading) {
  maps_.allowed_dirs.clear();
  EXPECT_EQ(load((root_ / "maps" / "good.osm").string()).result, MapLoadResult::PermissionDenied);
}

TEST_F(MapStoreTest, TheStoreSwapsAtomicallyAndKeepsOldMapsAliveForTheirHolders) {
  lanegeo::service::MapStore store;
  EXPECT_EQ(store.current(), nullptr);
  auto first = load((root_ / "maps" / "good.osm").string()).map;
  store.set(first);
  auto held = store.current();
  store.set(load((root_ / "maps" / "good.osm").string()).map);
  EXPECT_EQ(held, first);  // a frame in flight keeps its map
  EXPECT_NE(store.current(), first);
}

}  // namespace
