// OSM XML loading: marking types, lanelets (orientation, centre, successors), and every
// error path, on small hand-written files.
#include <gtest/gtest.h>

#include "io_test_util.hpp"
#include "lanegeo/io/map_loader.hpp"

namespace lanegeo::io {
namespace {

using core::MarkingType;
using test::ioErrorMessage;
using test::TempDir;
using test::writeFile;

/// A node in local metres.
std::string node(const std::string& id, double x, double y) {
  return "<node id='" + id + "' lat='0' lon='0'><tag k='local_x' v='" + std::to_string(x) +
         "'/><tag k='local_y' v='" + std::to_string(y) + "'/></node>\n";
}

std::string way(const std::string& id, const std::vector<std::string>& refs,
                const std::string& tags) {
  std::string text = "<way id='" + id + "'>";
  for (const auto& r : refs) text += "<nd ref='" + r + "'/>";
  return text + tags + "</way>\n";
}

std::string tag(const std::string& k, const std::string& v) {
  return "<tag k='" + k + "' v='" + v + "'/>";
}

std::string osm(const std::string& body) {
  return "<?xml version='1.0'?>\n<osm version='0.6'>\n" + body + "</osm>\n";
}

MapLoadOptions localOptions() {
  MapLoadOptions options;
  options.projection.type = Projection::Type::Local;
  return options;
}

TEST(OsmMapLoader, MarkingTypesFollowTheSubtypeRule) {
  TempDir dir;
  std::string body = node("1", 0, 0) + node("2", 10, 0);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"11", tag("type", "line_thin") + tag("subtype", "solid")},
      {"12", tag("type", "line_thin") + tag("subtype", "dashed")},
      {"13", tag("type", "line_thick") + tag("subtype", "solid_solid")},
      {"14", tag("type", "line_thin") + tag("subtype", "solid_dashed")},
      {"15", tag("type", "line_thin") + tag("subtype", "dashed_solid")},
      {"16", tag("type", "line_thin")},
      {"17", tag("type", "curbstone") + tag("subtype", "high")},
      {"18", ""},
      {"18446744073709551000", tag("type", "line_thick") + tag("subtype", "dashed")},
      {"-7", tag("type", "line_thin") + tag("subtype", "solid")}};
  for (const auto& [id, tags] : cases) body += way(id, {"1", "2"}, tags);
  const std::string path = writeFile(dir.file("types.osm"), osm(body));
  const MapData plain = loadMap(path, localOptions());
  ASSERT_EQ(plain.markings.size(), 8U);  // not the curbstone, not the untagged way
  const std::vector<std::pair<std::uint64_t, MarkingType>> expected = {
      {11, MarkingType::Solid},   {12, MarkingType::Dashed},  {13, MarkingType::Solid},
      {14, MarkingType::Solid},   {15, MarkingType::Solid},   {16, MarkingType::Unknown},
      {18446744073709551000ULL, MarkingType::Dashed},
      {static_cast<std::uint64_t>(-7), MarkingType::Solid}};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(plain.markings[i].id, expected[i].first);
    EXPECT_EQ(plain.markings[i].type, expected[i].second) << "way " << expected[i].first;
    ASSERT_EQ(plain.markings[i].points.size(), 2U);
    EXPECT_EQ(plain.markings[i].points[1], Eigen::Vector2d(10, 0));
  }
  MapLoadOptions with_untagged = localOptions();
  with_untagged.untagged_ways_as_unknown = true;
  const MapData all = loadMap(path, with_untagged);
  ASSERT_EQ(all.markings.size(), 9U);
  EXPECT_EQ(all.markings[6].id, 18U);  // file order: ... 16, (17 curbstone), 18, ...
  EXPECT_EQ(all.markings[6].type, MarkingType::Unknown);
}

/// Two lanelets in a row along +x, 3 m wide: A (x 0..10) then B (x 10..20).
std::string twoLanelets(const std::string& right_of_a, const std::string& one_way_b) {
  std::string body = node("1", 0, 3) + node("2", 10, 3) + node("3", 20, 3) +
                     node("4", 0, 0) + node("5", 10, 0) + node("6", 20, 0);
  body += way("101", {"1", "2"}, tag("type", "line_thin") + tag("subtype", "dashed"));
  body += way("102", right_of_a == "reversed" ? std::vector<std::string>{"5", "4"}
                                              : std::vector<std::string>{"4", "5"},
              tag("type", "line_thin") + tag("subtype", "solid"));
  body += way("103", {"2", "3"}, tag("type", "line_thin") + tag("subtype", "dashed"));
  body += way("104", {"5", "6"}, tag("type", "line_thin") + tag("subtype", "solid"));
  const auto lanelet = [](const std::string& id, const std::string& l, const std::string& r,
                          const std::string& extra) {
    return "<relation id='" + id + "'><member type='way' ref='" + l +
           "' role='left'/><member type='way' ref='" + r + "' role='right'/>" +
           tag("type", "lanelet") + tag("subtype", "road") + extra + "</relation>\n";
  };
  body += lanelet("201", "101", "102", tag("one_way", "yes"));
  body += lanelet("202", "103", "104", one_way_b.empty() ? "" : tag("one_way", one_way_b));
  body += lanelet("203", "101", "102", "");
  return osm(body);
}

TEST(OsmMapLoader, LaneletsBecomeLanesWithCentreAndSuccessors) {
  TempDir dir;
  // Lanelet 203 repeats 201's bounds; as a crosswalk it must not become a lane.
  std::string text = twoLanelets("forward", "no");
  const std::size_t dup = text.find("<relation id='203'");
  text.replace(text.find("v='road'", dup), 8, "v='crosswalk'");
  const MapData map = loadMap(writeFile(dir.file("lanes.osm"), text), localOptions());
  ASSERT_EQ(map.lanes.size(), 2U);  // the crosswalk is not drivable
  const Lane& a = map.lanes[0];
  EXPECT_EQ(a.id, 201U);
  EXPECT_FALSE(a.bidirectional);
  // Centre: bounds resampled at 1 m (10 segments), midpoints at y = 1.5.
  ASSERT_EQ(a.centre.size(), 11U);
  for (std::size_t i = 0; i < a.centre.size(); ++i) {
    EXPECT_NEAR(a.centre[i].x(), static_cast<double>(i), 1e-12);
    EXPECT_NEAR(a.centre[i].y(), 1.5, 1e-12);
  }
  EXPECT_EQ(a.successors, std::vector<std::uint64_t>{202});
  const Lane& b = map.lanes[1];
  EXPECT_TRUE(b.bidirectional);  // one_way=no
  EXPECT_TRUE(b.successors.empty());
}

// Computed centre lines count against max_centre_points before they are made, and a lanelet
// longer than any road is skipped: a few bytes with a far-away node would otherwise resample
// millions of points.
TEST(OsmMapLoader, LaneletsAreBoundedInLengthAndCentrePoints) {
  TempDir dir;
  const std::string path = writeFile(dir.file("lanes.osm"), twoLanelets("forward", "no"));
  MapLoadOptions options = localOptions();
  options.max_centre_points = 33;  // 3 lanelets x 11 points (10 m at 1 m)
  EXPECT_EQ(loadMap(path, options).lanes.size(), 3U);
  options.max_centre_points = 32;  // the third lanelet, 203, no longer fits
  const std::string message = ioErrorMessage([&] { loadMap(path, options); });
  EXPECT_CONTAINS(message, "lanes.osm: lanelet 203: its centre line at 1.000000 m spacing");
  EXPECT_CONTAINS(message, "above 32 (max_centre_points)");
  // A node 1e12 m away (bound 202's end): that lanelet is skipped, nothing resampled.
  std::string far = twoLanelets("forward", "no");
  const std::string node6 = node("6", 20, 0);
  far.replace(far.find(node6), node6.size(), node("6", 1e12, 0));
  const std::string far_path = writeFile(dir.file("far.osm"), far);
  const MapData skipped = loadMap(far_path, localOptions());
  ASSERT_EQ(skipped.lanes.size(), 2U);
  EXPECT_EQ(skipped.lanes[0].id, 201U);
  EXPECT_EQ(skipped.lanes[1].id, 203U);
  ASSERT_EQ(skipped.warnings.size(), 1U);
  EXPECT_CONTAINS(skipped.warnings[0], "far.osm: lanelet 202: a bound of 999999999990.000000 m");
  EXPECT_CONTAINS(skipped.warnings[0], "longer than max_lanelet_length_m = 20000.000000 m: skipped");
  // The markings alone (load_lanes false, as the service reads maps) are not affected.
  MapLoadOptions markings_only = localOptions();
  markings_only.load_lanes = false;
  EXPECT_EQ(loadMap(far_path, markings_only).markings.size(), 4U);
}

TEST(OsmMapLoader, BoundsRunningAgainstTheLaneletAreReversed) {
  TempDir dir;
  const MapData map =
      loadMap(writeFile(dir.file("rev.osm"), twoLanelets("reversed", "")), localOptions());
  ASSERT_GE(map.lanes.size(), 1U);
  const Lane& a = map.lanes[0];
  EXPECT_EQ(a.right.front(), Eigen::Vector2d(0, 0));  // way 102 is stored 5 -> 4
  EXPECT_EQ(a.right.back(), Eigen::Vector2d(10, 0));
  EXPECT_EQ(a.successors, std::vector<std::uint64_t>{202});
  // Swapping left and right members reverses the lane: it then runs in -x.
  std::string swapped = twoLanelets("forward", "");
  const std::size_t at = swapped.find("ref='101' role='left'");
  swapped.replace(at, 21, "ref='102' role='left'");
  swapped.replace(swapped.find("ref='102' role='right'", at), 22, "ref='101' role='right'");
  const MapData flipped = loadMap(writeFile(dir.file("swap.osm"), swapped), localOptions());
  EXPECT_EQ(flipped.lanes[0].centre.front(), Eigen::Vector2d(10, 1.5));
  EXPECT_EQ(flipped.lanes[0].left.front(), Eigen::Vector2d(10, 0));
}

const std::string kLine = tag("type", "line_thin");

TEST(OsmMapLoader, TwoWayLaneStoredTheOtherWayRoundIsASuccessor) {
  // A runs +x over x 0..10; C is stored running -x over x 20..10 (left bound at y = 0). Driven
  // backwards, C continues A, but only when C is two-way.
  const auto text = [](const std::string& one_way) {
    std::string body = node("1", 0, 3) + node("2", 10, 3) + node("3", 20, 3) + node("4", 0, 0) +
                       node("5", 10, 0) + node("6", 20, 0);
    body += way("101", {"1", "2"}, kLine) + way("102", {"4", "5"}, kLine);
    body += way("103", {"6", "5"}, kLine) + way("104", {"3", "2"}, kLine);
    const auto lanelet = [](const std::string& id, const std::string& l, const std::string& r,
                            const std::string& extra) {
      return "<relation id='" + id + "'><member type='way' ref='" + l +
             "' role='left'/><member type='way' ref='" + r + "' role='right'/>" +
             tag("type", "lanelet") + tag("subtype", "road") + extra + "</relation>\n";
    };
    return osm(body + lanelet("201", "101", "102", "") + lanelet("203", "103", "104", tag("one_way", one_way)));
  };
  TempDir dir;
  const MapData two_way = loadMap(writeFile(dir.file("two.osm"), text("no")), localOptions());
  ASSERT_EQ(two_way.lanes.size(), 2U);
  EXPECT_EQ(two_way.lanes[1].centre.front(), Eigen::Vector2d(20, 1.5));  // stored direction kept
  EXPECT_EQ(two_way.lanes[0].successors, std::vector<std::uint64_t>{203});
  EXPECT_TRUE(two_way.lanes[1].successors.empty());  // C's end (x = 10) meets A's end, not start
  const MapData one_way = loadMap(writeFile(dir.file("one.osm"), text("yes")), localOptions());
  EXPECT_TRUE(one_way.lanes[0].successors.empty());
}

struct OsmErrorCase {
  std::string name;
  std::string text;
  bool local;
  std::string expected;  // substring of the message, after "<file>: "
};

class OsmMapLoaderErrors : public ::testing::TestWithParam<OsmErrorCase> {};

TEST_P(OsmMapLoaderErrors, NameFileElementAndReason) {
  TempDir dir;
  const std::string path = writeFile(dir.file("bad.osm"), GetParam().text);
  MapLoadOptions options = localOptions();
  if (!GetParam().local) options.projection = {Projection::Type::Utm, {49.0, 8.4}};
  const std::string message = ioErrorMessage([&] { loadMap(path, options); });
  EXPECT_CONTAINS(message, path + ":");
  EXPECT_CONTAINS(message, GetParam().expected);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, OsmMapLoaderErrors,
    ::testing::Values(
        OsmErrorCase{"MissingNodeReference", osm(node("1", 0, 0) + way("10", {"1", "99"}, kLine)),
                     true, "way 10: missing node reference 99"},
        OsmErrorCase{"BadLat", osm("<node id='1' lat='49.x' lon='8.4'/>"), false,
                     "node 1: bad number in lat: '49.x'"},
        OsmErrorCase{"MissingLon", osm("<node id='1' lat='49.0'/>"), false, "node 1: missing lon"},
        OsmErrorCase{"NanLat", osm("<node id='1' lat='nan' lon='8.4'/>"), false,
                     "node 1: bad number in lat: 'nan'"},
        OsmErrorCase{"LatOutOfRange", osm("<node id='1' lat='91' lon='8.4'/>"), false,
                     "node 1: lat/lon out of range"},
        OsmErrorCase{"LocalWithoutTags", osm("<node id='1' lat='49' lon='8.4'/>"), true,
                     "node 1: missing local_x tag"},
        OsmErrorCase{"BadLocalY",
                     osm("<node id='1'><tag k='local_x' v='1'/><tag k='local_y' v='2m'/></node>"),
                     true, "node 1: bad number in local_y tag: '2m'"},
        OsmErrorCase{"BadNodeId", osm("<node id='x1' lat='0' lon='0'/>"), false,
                     "node 'x1': bad or missing id"},
        OsmErrorCase{"DuplicateNode", osm(node("1", 0, 0) + node("1", 1, 1)), true,
                     "node 1: duplicate node id"},
        OsmErrorCase{"Truncated",
                     "<?xml version='1.0'?>\n<osm version='0.6'>\n" + node("1", 0, 0) +
                         "<way id='10'><nd ref='1'/>\n<nd ref",
                     true, ":4: XML: truncated file: unterminated tag"},
        OsmErrorCase{"TruncatedInsideElement",
                     "<?xml version='1.0'?>\n<osm version='0.6'>\n" + node("1", 0, 0) +
                         "<way id='10'><nd ref='1'/>\n<nd ref='1'/>\n",
                     true, ":4: XML: truncated file: element not closed"},
        OsmErrorCase{"MismatchedTags",
                     osm(node("1", 0, 0) + "<node id='2' lat='0' lon='0'>\n<tag k='a' v='b'></node>\n"),
                     true, ":5: XML: Start-end tags mismatch (malformed file)"},
        OsmErrorCase{"ContentAfterRoot", osm(node("1", 0, 0)) + "<node id='2'/>\n", true,
                     ":5: XML: content after </osm>"},
        OsmErrorCase{"TruncatedAfterElement",
                     "<?xml version='1.0'?>\n<osm version='0.6'>\n" + node("1", 0, 0), true,
                     ":4: XML: truncated file: <osm> is not closed"},
        OsmErrorCase{"NotOsm", "<?xml version='1.0'?>\n<gpx/>\n", true,
                     ":2: XML: no <osm> root element (the document starts with another element)"},
        OsmErrorCase{"EmptyFile", "", true, ":1: XML: no <osm> root element (empty or not OSM XML)"},
        OsmErrorCase{"LaneletMemberMissing",
                     osm(node("1", 0, 0) + node("2", 1, 0) + way("10", {"1", "2"}, kLine) +
                         "<relation id='5'><member type='way' ref='10' role='left'/>"
                         "<member type='way' ref='11' role='right'/>" +
                         tag("type", "lanelet") + tag("subtype", "road") + "</relation>"),
                     true, "relation 5: missing way reference '11' (role right)"},
        OsmErrorCase{"BadSuccessorList",
                     osm(node("1", 0, 0) + node("2", 1, 0) + node("3", 0, 3) + node("4", 1, 3) +
                         way("10", {"1", "2"}, kLine) + way("11", {"3", "4"}, kLine) +
                         "<relation id='5'><member type='way' ref='11' role='left'/>"
                         "<member type='way' ref='10' role='right'/>" +
                         tag("type", "lanelet") + tag("subtype", "road") +
                         tag("lanegeo:successors", "6;x") + "</relation>"),
                     true, "relation 5: bad id in lanegeo:successors: 'x'"}),
    [](const ::testing::TestParamInfo<OsmErrorCase>& param_info) { return param_info.param.name; });

TEST(OsmMapLoader, FileAndOptionErrors) {
  TempDir dir;
  EXPECT_CONTAINS(ioErrorMessage([&] { loadMap(dir.file("absent.osm"), localOptions()); }),
                  "absent.osm: no such file");
  const std::string txt = writeFile(dir.file("map.txt"), osm(""));
  EXPECT_CONTAINS(ioErrorMessage([&] { loadMap(txt, localOptions()); }),
                  "map.txt: unknown map format '.txt'");
  MapLoadOptions explicit_osm = localOptions();
  explicit_osm.format = MapFormat::Osm;
  EXPECT_TRUE(loadMap(txt, explicit_osm).markings.empty());  // explicit format wins
  MapLoadOptions bad_origin;
  bad_origin.projection = {Projection::Type::Utm, {95.0, 8.4}};
  EXPECT_CONTAINS(ioErrorMessage([&] { loadMap(txt, bad_origin); }),
                  "map.txt: projection.origin: lat/lon out of the UTM range");
}

TEST(OsmMapLoader, MarkingWithOneNodeIsSkippedWithAWarning) {
  TempDir dir;
  const std::string path = writeFile(
      dir.file("one.osm"), osm(node("1", 0, 0) + node("2", 5, 0) + way("10", {"1"}, kLine) +
                               way("11", {"1", "2"}, kLine)));
  const MapData map = loadMap(path, localOptions());
  ASSERT_EQ(map.markings.size(), 1U);
  EXPECT_EQ(map.markings[0].id, 11U);
  ASSERT_EQ(map.warnings.size(), 1U);
  EXPECT_CONTAINS(map.warnings[0], "way 10: marking with fewer than 2 nodes skipped");
}

}  // namespace
}  // namespace lanegeo::io
