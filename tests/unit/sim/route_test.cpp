// Route planning over hand-built lane maps: loops, dead ends, turnarounds, junctions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lanegeo/sim/route.hpp"

namespace lanegeo::sim {
namespace {
using Eigen::Vector2d;

io::Lane lane(std::uint64_t id, const Vector2d& a, const Vector2d& b, std::vector<std::uint64_t> succ = {}) {
  io::Lane l;
  l.id = id;
  l.centre = {a, 0.5 * (a + b), b};
  l.successors = std::move(succ);
  return l;
}

// Square of side 100 m driven counter-clockwise: lanes 1 -> 2 -> 3 -> 4 -> 1.
io::MapData square() {
  io::MapData m;
  m.lanes = {lane(1, {0, 0}, {100, 0}, {2}), lane(2, {100, 0}, {100, 100}, {3}),
             lane(3, {100, 100}, {0, 100}, {4}), lane(4, {0, 100}, {0, 0}, {1})};
  return m;
}

RouteConfig km(double length_km, std::uint64_t start = 0) {
  RouteConfig c;
  c.length_km = length_km;
  c.start_lane_id = start;
  c.successor_max_heading_change_deg = 100.0;  // the square's corners turn by 90 deg
  return c;
}

TEST(Route, LoopIsDrivenToExactlyTheAskedLength) {
  const PlannedRoute r = planRoute(square(), km(1.0, 1), 30.0, 1);
  EXPECT_DOUBLE_EQ(r.length_m, 1000.0);
  EXPECT_FALSE(r.stopped_early);
  ASSERT_EQ(r.lane_ids.size(), 10U);  // 10 sides of 100 m
  for (std::size_t k = 0; k < r.lane_ids.size(); ++k) EXPECT_EQ(r.lane_ids[k], 1 + k % 4);
  EXPECT_EQ(r.segment_lane_ids.size() + 1, r.path.size());
  EXPECT_TRUE(r.junction_s_m.empty());  // one successor everywhere: no junction
}

TEST(Route, DeadEndWithNothingNearbyStopsEarlyAndSaysSo) {
  io::MapData m;
  m.lanes = {lane(7, {0, 0}, {100, 0})};
  const PlannedRoute r = planRoute(m, km(1.0), 30.0, 1);
  EXPECT_TRUE(r.stopped_early);
  EXPECT_DOUBLE_EQ(r.length_m, 100.0);
  const bool said_why = std::any_of(r.warnings.begin(), r.warnings.end(),
                                    [](const std::string& w) { return w.find("dead end") != std::string::npos; });
  EXPECT_TRUE(said_why);
}

TEST(Route, DeadEndsAreLeftByTurningOntoTheOppositeLane) {
  // A 100 m two-lane road closed at both ends: 3.5 m between the lane centres.
  io::MapData m;
  m.lanes = {lane(1, {0, 0}, {100, 0}), lane(2, {100, 3.5}, {0, 3.5})};
  const PlannedRoute r = planRoute(m, km(0.5, 1), 30.0, 1);
  EXPECT_FALSE(r.stopped_early);
  EXPECT_DOUBLE_EQ(r.length_m, 500.0);
  EXPECT_GE(r.turnarounds, 3);  // 100 m + U-turn (~15 m) each time
  // No jumps: path steps are the lanes' own 50 m segments or the turnaround's short ones.
  for (std::size_t k = 1; k < r.path.size(); ++k) EXPECT_LE((r.path[k] - r.path[k - 1]).norm(), 50.0 + 1e-9);
}

TEST(Route, TwoWayLaneIsDrivenBackWhenItIsADeadEnd) {
  io::MapData m;
  m.lanes = {lane(3, {0, 0}, {50, 0})};
  m.lanes[0].bidirectional = true;
  const PlannedRoute r = planRoute(m, km(0.3, 3), 30.0, 2);
  EXPECT_FALSE(r.stopped_early);
  EXPECT_GE(r.turnarounds, 2);
}

TEST(Route, BranchWithDivergingSuccessorsIsAJunction) {
  // Lane 1 ends at (100, 0); lane 2 goes straight on, lane 3 turns left (north).
  io::MapData m;
  m.lanes = {lane(1, {0, 0}, {100, 0}, {2, 3}), lane(2, {100, 0}, {200, 0}), lane(3, {100, 0}, {100, 100})};
  m.lanes[2].centre = {{100, 0}, {110, 1}, {115, 5}, {115, 100}};
  const PlannedRoute r = planRoute(m, km(0.15, 1), 30.0, 1);
  ASSERT_EQ(r.junction_s_m.size(), 1U);
  EXPECT_DOUBLE_EQ(r.junction_s_m[0], 100.0);
  ASSERT_EQ(r.lane_ids.size(), 2U);
  EXPECT_TRUE(r.lane_ids[1] == 2 || r.lane_ids[1] == 3);
}

TEST(Route, MarkedBranchIsPreferred) {
  // Lane 1 forks into 2 (straight, a painted line 1.75 m beside it) and 3 (left, no paint).
  io::MapData m;
  m.lanes = {lane(1, {0, 0}, {100, 0}, {2, 3}), lane(2, {100, 0}, {200, 0}), lane(3, {100, 0}, {100, 100})};
  m.markings.push_back({1, core::MarkingType::Solid, {{0.0, 1.75}, {200.0, 1.75}}});
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const PlannedRoute r = planRoute(m, km(0.15, 1), 30.0, seed);
    ASSERT_EQ(r.lane_ids.size(), 2U);
    EXPECT_EQ(r.lane_ids[1], 2U);
    EXPECT_NEAR(r.marked_length_m, 150.0, 1e-9);  // lanes 1 and 2 fully marked, cut at 150 m
  }
  RouteConfig any = km(0.15, 1);
  any.prefer_marked_lanes = false;
  bool took_unmarked = false;
  for (std::uint64_t seed = 1; seed <= 20 && !took_unmarked; ++seed) took_unmarked = planRoute(m, any, 30.0, seed).lane_ids[1] == 3;
  EXPECT_TRUE(took_unmarked);
}

TEST(Route, DeclaredSuccessorFarAwayIsNotAJump) {
  io::MapData m;
  m.lanes = {lane(1, {0, 0}, {100, 0}, {2}), lane(2, {500, 500}, {600, 500})};
  const PlannedRoute r = planRoute(m, km(1.0, 1), 30.0, 1);
  EXPECT_TRUE(r.stopped_early);
  EXPECT_DOUBLE_EQ(r.length_m, 100.0);
}

TEST(Route, SuccessorsFoundGeometricallyWhenNotDeclared) {
  io::MapData m = square();
  for (auto& l : m.lanes) l.successors.clear();
  const PlannedRoute r = planRoute(m, km(0.8, 2), 30.0, 1);
  EXPECT_FALSE(r.stopped_early);
  EXPECT_EQ(r.lane_ids.front(), 2U);
  EXPECT_EQ(r.lane_ids[1], 3U);
}

TEST(Route, LaneWithOnlyBoundsGetsTheirMiddleAsCentre) {
  io::MapData m;
  io::Lane l;
  l.id = 5;
  l.left = {{0, 1.75}, {100, 1.75}};
  l.right = {{0, -1.75}, {100, -1.75}};
  m.lanes = {l};
  const PlannedRoute r = planRoute(m, km(1.0), 30.0, 1);
  EXPECT_DOUBLE_EQ(r.length_m, 100.0);
  for (const auto& p : r.path) EXPECT_NEAR(p.y(), 0.0, 1e-12);
}

TEST(Route, BadInputsThrow) {
  EXPECT_THROW(planRoute(io::MapData{}, km(1.0), 30.0, 1), std::invalid_argument);
  EXPECT_THROW(planRoute(square(), km(1.0, 99), 30.0, 1), std::invalid_argument);
}

TEST(Route, SameSeedSameRoute) {
  io::MapData m;  // a junction with two choices, driven round a figure of two loops
  m.lanes = {lane(1, {0, 0}, {100, 0}), lane(2, {100, 0}, {100, 100}), lane(3, {100, 100}, {0, 100}),
             lane(4, {0, 100}, {0, 0}), lane(5, {100, 0}, {100, -100}), lane(6, {100, -100}, {0, -100}),
             lane(7, {0, -100}, {0, 0})};
  RouteConfig c = km(3.0, 1);
  c.prefer_unvisited = false;
  const PlannedRoute a = planRoute(m, c, 30.0, 11), b = planRoute(m, c, 30.0, 11);
  EXPECT_EQ(a.lane_ids, b.lane_ids);
  bool differs = false;
  for (std::uint64_t seed = 12; seed < 20 && !differs; ++seed) differs = planRoute(m, c, 30.0, seed).lane_ids != a.lane_ids;
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace lanegeo::sim
