// Network generator: counts and geometry computed by hand from the grid layout.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "lanegeo/sim/network_generator.hpp"

namespace lanegeo::sim {
namespace {

NetworkConfig townOnly(double removed_fraction) {
  NetworkConfig c;
  c.town.removed_street_fraction = removed_fraction;
  c.rural.enabled = false;
  c.motorway.enabled = false;
  return c;
}

TEST(NetworkGenerator, FullGridCountsJunctionsLanesAndMarkings) {
  // 5 x 4 nodes: 6 interior 4-way, 10 border T, 4 corner bends; 31 streets.
  const GeneratedNetwork net = buildNetwork(townOnly(0.0), 1);
  EXPECT_EQ(net.four_way_junctions, 6);
  EXPECT_EQ(net.t_junctions, 10);
  EXPECT_EQ(net.stop_lines, 6 * 4 + 10 * 1);  // every arm of a 4-way, the stem of a T
  // Lanes: 31 streets x 4 + connectors (4-way 16, T 8, bend 4) = 124 + 96 + 80 + 16.
  EXPECT_EQ(net.map.lanes.size(), 316U);
  // Markings: 5 per street + kerb corners (4 / 3 / 2 per node) + stop lines = 155 + 62 + 34.
  EXPECT_EQ(net.map.markings.size(), 251U);
}

TEST(NetworkGenerator, RuralLoopTurnsTwoBorderTJunctionsIntoFourWay) {
  NetworkConfig c = townOnly(0.0);
  c.rural.enabled = true;
  const GeneratedNetwork net = buildNetwork(c, 3);
  EXPECT_EQ(net.four_way_junctions, 8);
  EXPECT_EQ(net.t_junctions, 8);
  EXPECT_EQ(net.stop_lines, 8 * 4 + 8);
  EXPECT_EQ(net.rural_lane_ids.size(), 1U);  // one lane per direction; the forward one listed
}

TEST(NetworkGenerator, RemovingEveryRemovableStreetLeavesOnlyTJunctions) {
  // Greedy in street order: (1,1)-(2,1), (1,2)-(2,2), (3,1)-(3,2) go; all 6 interior -> T.
  const GeneratedNetwork net = buildNetwork(townOnly(1.0), 1);
  EXPECT_EQ(net.four_way_junctions, 0);
  EXPECT_EQ(net.t_junctions, 16);
  EXPECT_EQ(net.stop_lines, 16);
}

TEST(NetworkGenerator, StreetCrossSectionHasLaneWidthSpacedMarkings) {
  // Street (0,0)-(170,0): a corner and a T, both with junction radius 2 * 3.5 + 8 = 15 m.
  const GeneratedNetwork net = buildNetwork(townOnly(0.0), 1);
  std::set<double> offsets;
  for (const auto& m : net.map.markings) {
    bool on_street = m.points.size() >= 2;
    for (const auto& p : m.points) on_street = on_street && std::abs(p.y()) < 7.5 && p.x() > 10.0 && p.x() < 160.0;
    if (!on_street || std::abs(m.points.front().y() - m.points.back().y()) > 1e-9) continue;
    if (std::abs(m.points.front().x() - m.points.back().x()) < 100.0) continue;  // stop lines
    EXPECT_NEAR(std::min(m.points.front().x(), m.points.back().x()), 15.0, 1e-9);
    EXPECT_NEAR(std::max(m.points.front().x(), m.points.back().x()), 155.0, 1e-9);
    const double y = m.points.front().y();
    offsets.insert(std::round(y * 100.0) / 100.0);
    const bool divider = std::abs(std::abs(y) - 3.5) < 1e-9;
    EXPECT_EQ(m.type, divider ? core::MarkingType::Dashed : core::MarkingType::Solid) << "y = " << y;
  }
  EXPECT_EQ(offsets, (std::set<double>{-7.0, -3.5, 0.0, 3.5, 7.0}));
  int street_lanes = 0;
  for (const auto& lane : net.map.lanes) {
    const auto& c = lane.centre;
    if (std::abs(c.front().y() - c.back().y()) > 1e-9 || std::abs(c.front().y()) > 7.0) continue;
    if (std::abs(c.front().x() - c.back().x()) < 139.0 || c.front().x() > 160.0) continue;
    ++street_lanes;
    const bool eastbound = c.back().x() > c.front().x();
    const double y = c.front().y();
    // Right-hand traffic: eastbound lanes south of the axis at -1.75 / -5.25, westbound north.
    EXPECT_TRUE(eastbound ? (std::abs(y + 1.75) < 1e-9 || std::abs(y + 5.25) < 1e-9)
                          : (std::abs(y - 1.75) < 1e-9 || std::abs(y - 5.25) < 1e-9)) << y;
    for (std::size_t k = 0; k < lane.left.size(); ++k) EXPECT_NEAR((lane.left[k] - lane.right[k]).norm(), 3.5, 1e-9);
  }
  EXPECT_EQ(street_lanes, 4);
}

TEST(NetworkGenerator, DashPatternsPerRoadClass) {
  const GeneratedNetwork net = buildNetwork(NetworkConfig{}, 2);
  std::size_t dashed = 0;
  for (const auto& m : net.map.markings) {
    if (m.type != core::MarkingType::Dashed) {
      EXPECT_EQ(net.dash_patterns.by_marking_id.count(m.id), 0U);
      continue;
    }
    ++dashed;
    ASSERT_EQ(net.dash_patterns.by_marking_id.count(m.id), 1U);
    const DashPattern& p = net.dash_patterns.forMarking(m.id);
    // Town (x in [0, 680], y in [0, 450]): 3 m / 6 m; rural road and motorway: 6 m / 12 m.
    bool in_town = true;
    for (const auto& q : m.points) in_town = in_town && q.x() > -10.0 && q.x() < 690.0 && q.y() > -10.0 && q.y() < 460.0;
    EXPECT_DOUBLE_EQ(p.dash_length_m, in_town ? 3.0 : 6.0);
    EXPECT_DOUBLE_EQ(p.gap_length_m, in_town ? 6.0 : 12.0);
  }
  EXPECT_GT(dashed, 50U);
}

TEST(NetworkGenerator, MotorwayIsADualCarriagewayWithThreeLanesEach) {
  NetworkConfig c;
  c.town.enabled = false;
  c.rural.enabled = false;
  const GeneratedNetwork net = buildNetwork(c, 5);
  // 2 inner edges + 2 x 2 dashed dividers + 2 outer edges; 3 lanes per carriageway.
  EXPECT_EQ(net.map.markings.size(), 8U);
  EXPECT_EQ(net.map.lanes.size(), 6U);
  std::vector<double> start_y;
  for (const auto& m : net.map.markings) {
    EXPECT_NEAR(m.points.front().x(), 0.0, 1e-9);  // the section starts straight, heading east
    start_y.push_back(m.points.front().y() + 3000.0);
  }
  std::sort(start_y.begin(), start_y.end());
  // Offsets: median 4 m -> +-2, dividers +-(2 + 3.75), +-(2 + 7.5), edges +-(2 + 11.25).
  const std::vector<double> expected{-13.25, -9.5, -5.75, -2.0, 2.0, 5.75, 9.5, 13.25};
  for (std::size_t k = 0; k < expected.size(); ++k) EXPECT_NEAR(start_y[k], expected[k], 1e-6);
  for (const auto& lane : net.map.lanes) {
    EXPECT_TRUE(lane.successors.empty());  // open ends
    EXPECT_NEAR((lane.left[0] - lane.right[0]).norm(), 3.75, 1e-9);
  }
}

TEST(NetworkGenerator, EveryTownAndRuralLaneContinuesWhereItEnds) {
  NetworkConfig c;
  c.motorway.enabled = false;
  const GeneratedNetwork net = buildNetwork(c, 4);
  std::unordered_map<std::uint64_t, const io::Lane*> by_id;
  for (const auto& lane : net.map.lanes) by_id[lane.id] = &lane;
  for (const auto& lane : net.map.lanes) {
    ASSERT_FALSE(lane.successors.empty()) << "lane " << lane.id;
    for (std::uint64_t s : lane.successors) {
      ASSERT_EQ(by_id.count(s), 1U);
      EXPECT_LT((by_id[s]->centre.front() - lane.centre.back()).norm(), 1e-9);
    }
    EXPECT_EQ(net.lane_speed_limits_mps.count(lane.id), 1U);
  }
}

TEST(NetworkGenerator, SameSeedSameNetwork) {
  const io::MapData a = generateNetwork(NetworkConfig{}, 9), b = generateNetwork(NetworkConfig{}, 9);
  ASSERT_EQ(a.markings.size(), b.markings.size());
  for (std::size_t k = 0; k < a.markings.size(); ++k) {
    ASSERT_EQ(a.markings[k].points.size(), b.markings[k].points.size());
    for (std::size_t i = 0; i < a.markings[k].points.size(); ++i) EXPECT_EQ(a.markings[k].points[i], b.markings[k].points[i]);
  }
  const io::MapData c = generateNetwork(NetworkConfig{}, 10);  // other removed streets, rural, motorway
  bool differs = a.markings.size() != c.markings.size();
  for (std::size_t k = 0; k < a.markings.size() && !differs; ++k) {
    differs = a.markings[k].points.size() != c.markings[k].points.size() ||
              a.markings[k].points.back() != c.markings[k].points.back();
  }
  EXPECT_TRUE(differs);
}

TEST(NetworkGenerator, InvalidConfigNamesTheField) {
  NetworkConfig c;
  c.town.nodes_x = 1;
  try {
    buildNetwork(c, 1);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("town.nodes_x"), std::string::npos) << e.what();
  }
  NetworkConfig none;
  none.town.enabled = none.rural.enabled = none.motorway.enabled = false;
  EXPECT_THROW(buildNetwork(none, 1), std::invalid_argument);
}

}  // namespace
}  // namespace lanegeo::sim
