#include "lanegeo/core/lane_map.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

#include "core_test_scenes.hpp"
#include "lanegeo/core/local_map.hpp"

namespace lanegeo::core {
namespace {

TEST(LaneMap, ResamplesAndKeepsIdsAndTypes) {
  const std::uint64_t big_id = (1ULL << 40) + 3;  // real OSM ids exceed 2^31
  const auto map = LaneMap::build({{big_id, MarkingType::Dashed, {{0, 0}, {10, 0}}}});
  ASSERT_EQ(map->markings().size(), 1U);
  EXPECT_EQ(map->markings()[0].id, big_id);
  EXPECT_EQ(map->points().size(), 11U);  // 1 m step
  EXPECT_EQ(map->markingOf(5).type, MarkingType::Dashed);
  EXPECT_EQ(map->points()[5].type, MarkingType::Dashed);
}

TEST(LaneMap, SkipsUnusableMarkingsWithWarnings) {
  const auto map = LaneMap::build({{1, MarkingType::Solid, {{0, 0}}},
                                   {2, MarkingType::Solid, {{0, 0}, {0, 0}, {NAN, 0}}},
                                   {3, MarkingType::Solid, {{0, 0}, {NAN, 1}, {5, 0}}}});
  EXPECT_EQ(map->markings().size(), 1U);
  EXPECT_EQ(map->markings()[0].id, 3U);
  ASSERT_EQ(map->warnings().size(), 4U);  // 1 skipped, 2 dropped + skipped, 3 dropped
  EXPECT_NE(map->warnings()[0].find("marking 1"), std::string::npos);
}

// countPoints, by hand: a 10 m line gives 0, 1, ..., 10 m (11); a 2.7 m line 0, 1, 2 m and its
// end (0.7 m > half a step: 4); markings of fewer than 2 usable points none; a 100 m line capped
// at max_points_per_marking 5. Each equals what the built map holds.
TEST(LaneMap, CountPointsIsWhatTheBuiltMapHolds) {
  const std::vector<MapMarking> markings = {{1, MarkingType::Solid, {{0, 0}, {10, 0}}},
                                            {2, MarkingType::Dashed, {{0, 5}, {2.7, 5}}},
                                            {3, MarkingType::Solid, {{0, 0}, {NAN, 0}}},
                                            {4, MarkingType::Solid, {{0, 9}, {0, 9}}}};
  EXPECT_EQ(LaneMap::countPoints(markings), 15U);
  EXPECT_EQ(LaneMap::build(markings)->points().size(), 15U);
  LaneMapConfig capped;
  capped.max_points_per_marking = 5;
  const std::vector<MapMarking> long_line = {{5, MarkingType::Solid, {{0, 0}, {100, 0}}}};
  EXPECT_EQ(LaneMap::countPoints(long_line, capped), 5U);
  EXPECT_EQ(LaneMap::build(long_line, capped)->points().size(), 5U);
  EXPECT_EQ(LaneMap::countPoints({}), 0U);
}

TEST(LaneMap, InvalidConfigThrowsNamingTheField) {
  LaneMapConfig cfg;
  cfg.dalmr.resample_step_m = 0.0;
  try {
    LaneMap m({}, cfg);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("resample_step_m"), std::string::npos);
  }
}

TEST(LaneMap, RadiusQueryEqualsBruteForce) {
  const auto map = LaneMap::build(test::intersection());
  Xoshiro256ss rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const double cx = uniformReal(rng, -50.0, 50.0);
    const Eigen::Vector2d c(cx, uniformReal(rng, -50.0, 50.0));
    std::vector<std::uint32_t> got;
    map->radiusQuery(c, 12.0, got);
    std::sort(got.begin(), got.end());
    std::vector<std::uint32_t> want;
    for (std::size_t i = 0; i < map->points().size(); ++i)
      if ((map->points()[i].position - c).norm() <= 12.0) want.push_back(static_cast<std::uint32_t>(i));
    EXPECT_EQ(got, want) << "centre " << c.transpose();
  }
}

TEST(LaneMap, ConcurrentReadersSeeTheSameAnswers) {
  const std::shared_ptr<const LaneMap> map = LaneMap::build(test::intersection());
  std::vector<std::size_t> counts(4, 0);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < counts.size(); ++t)
    threads.emplace_back([&, t] {
      std::vector<std::uint32_t> out;
      for (int k = 0; k < 200; ++k) {
        out.clear();
        map->radiusQuery({1.0, 2.0}, 20.0, out);
      }
      counts[t] = out.size();
    });
  for (std::thread& t : threads) t.join();
  for (const std::size_t c : counts) EXPECT_EQ(c, counts[0]);
  EXPECT_GT(counts[0], 0U);
}

// Ends: positions and outward directions of the first and last point.
TEST(LaneMapEnds, PositionsAndOutwardDirections) {
  // Solid (0,0)-(3,0)-(3,4): front outward = (0,0)-(3,0) normalised = (-1, 0); back outward
  // = (3,4)-(3,0) normalised = (0, 1). A lone solid line: both ends free.
  const auto map = LaneMap::build({{7, MarkingType::Solid, {{0, 0}, {3, 0}, {3, 4}}}});
  const auto& e = map->endsOf(0);
  EXPECT_NEAR((e[0].position - Eigen::Vector2d(0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((e[0].outward - Eigen::Vector2d(-1, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((e[1].position - Eigen::Vector2d(3, 4)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((e[1].outward - Eigen::Vector2d(0, 1)).norm(), 0.0, 1e-12);
  EXPECT_TRUE(e[0].free);
  EXPECT_TRUE(e[1].free);
}

TEST(LaneMapEnds, WaysThatMeetAreNotFreeEnds) {
  // A (0,0)-(10,0) and B (10,0)-(20,0) share (10,0); C starts 0.2 m above A's point (5,0);
  // D starts 0.5 m above A's point (3,0), farther than end_join_radius_m = 0.3.
  const std::vector<MapMarking> m{{1, MarkingType::Solid, {{0, 0}, {10, 0}}},
                                  {2, MarkingType::Solid, {{10, 0}, {20, 0}}},
                                  {3, MarkingType::Solid, {{5, 0.2}, {5, 10}}},
                                  {4, MarkingType::Solid, {{3, 0.5}, {3, -10}}}};
  const auto map = LaneMap::build(m);
  EXPECT_TRUE(map->endsOf(0)[0].free);    // (0,0): nothing else within 0.3
  EXPECT_FALSE(map->endsOf(0)[1].free);   // (10,0): B's first point
  EXPECT_FALSE(map->endsOf(1)[0].free);   // (10,0): A's last point
  EXPECT_TRUE(map->endsOf(1)[1].free);    // (20,0)
  EXPECT_FALSE(map->endsOf(2)[0].free);   // (5,0.2): A's (5,0) at 0.2 m
  EXPECT_TRUE(map->endsOf(2)[1].free);    // (5,10)
  EXPECT_TRUE(map->endsOf(3)[0].free);    // (3,0.5): A's nearest point (3,0) at 0.5 m
  EXPECT_TRUE(map->endsOf(3)[1].free);    // (3,-10)
  LaneMapConfig no_join;
  no_join.end_join_radius_m = 0.0;  // 0 disables the join test
  const auto open = LaneMap::build(m, no_join);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_TRUE(open->endsOf(k)[0].free && open->endsOf(k)[1].free) << k;
}

TEST(LaneMapEnds, JoinIsMeasuredToTheLineNotOnlyToItsSamplePoints) {
  // A is 10.4 m long: resampled at 0, 1, ..., 10 m, its last point (10.4, 0) is not a DA-LMR
  // point (remainder 0.4 <= half a step). B starts exactly there: B's front end still meets
  // A (distance 0 to A's line, 0.4 to its nearest sample). C's front end is 0.1 m above A's
  // line at x = 5.5, halfway between A's samples (5, 0) and (6, 0) (0.51 m from each).
  const auto map = LaneMap::build({{1, MarkingType::Solid, {{0, 0}, {10.4, 0}}},
                                   {2, MarkingType::Solid, {{10.4, 0}, {20, 0}}},
                                   {3, MarkingType::Solid, {{5.5, 0.1}, {5.5, 10}}}});
  EXPECT_FALSE(map->endsOf(0)[1].free);  // (10.4, 0): B's first point
  EXPECT_FALSE(map->endsOf(1)[0].free);  // (10.4, 0): the end of A's line
  EXPECT_FALSE(map->endsOf(2)[0].free);  // (5.5, 0.1): 0.1 m from A's line
  EXPECT_TRUE(map->endsOf(0)[0].free);
  EXPECT_TRUE(map->endsOf(1)[1].free);
  EXPECT_TRUE(map->endsOf(2)[1].free);
  // 0.35 m above A's line (> 0.3): free again.
  const auto apart = LaneMap::build({{1, MarkingType::Solid, {{0, 0}, {10.4, 0}}},
                                     {3, MarkingType::Solid, {{5.5, 0.35}, {5.5, 10}}}});
  EXPECT_TRUE(apart->endsOf(1)[0].free);
}

TEST(LaneMapEnds, DashedLinesDrawnWholeHaveNoFreeEnds) {
  // Lanelet2 style: Dashed lengths 100, 100, 5 -> median 100 > 15: no Dashed end is free,
  // not even the 5 m one's; the solid line's ends are.
  const auto whole = LaneMap::build({{1, MarkingType::Dashed, {{0, 0}, {100, 0}}},
                                     {2, MarkingType::Dashed, {{0, 10}, {100, 10}}},
                                     {3, MarkingType::Dashed, {{0, 20}, {5, 20}}},
                                     {4, MarkingType::Solid, {{0, 30}, {8, 30}}}});
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_FALSE(whole->endsOf(k)[0].free) << k;
    EXPECT_FALSE(whole->endsOf(k)[1].free) << k;
  }
  EXPECT_TRUE(whole->endsOf(3)[0].free && whole->endsOf(3)[1].free);
  // Aerial-imagery style: Dashed 3, 3, 3, 40 m -> median (upper, of 4) 3 <= 15: the single
  // dashes have free ends, the 40 m Dashed marking (> 15) has none; a solid line's are free.
  const auto dashes = LaneMap::build({{1, MarkingType::Dashed, {{0, 0}, {3, 0}}},
                                      {2, MarkingType::Dashed, {{9, 0}, {12, 0}}},
                                      {3, MarkingType::Dashed, {{18, 0}, {21, 0}}},
                                      {4, MarkingType::Dashed, {{0, 10}, {40, 10}}},
                                      {5, MarkingType::Solid, {{0, 20}, {40, 20}}}});
  for (std::size_t k = 0; k < 3; ++k) EXPECT_TRUE(dashes->endsOf(k)[0].free && dashes->endsOf(k)[1].free) << k;
  EXPECT_FALSE(dashes->endsOf(3)[0].free);
  EXPECT_FALSE(dashes->endsOf(3)[1].free);
  EXPECT_TRUE(dashes->endsOf(4)[0].free && dashes->endsOf(4)[1].free);
  LaneMapConfig strict;
  strict.max_dash_length_m = 2.0;  // now the median 3 > 2 as well: no Dashed end is free
  const auto strict_map = LaneMap::build({{1, MarkingType::Dashed, {{0, 0}, {3, 0}}}}, strict);
  EXPECT_FALSE(strict_map->endsOf(0)[0].free);
}

TEST(LaneMapEnds, InvalidEndConfigThrowsNamingTheField) {
  const auto expectThrowNaming = [](const LaneMapConfig& cfg, const std::string& field) {
    try {
      LaneMap m({{1, MarkingType::Solid, {{0, 0}, {1, 0}}}}, cfg);
      ADD_FAILURE() << "expected std::invalid_argument for " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  for (const double bad : {-0.1, std::nan(""), std::numeric_limits<double>::infinity()}) {
    LaneMapConfig cfg;
    cfg.end_join_radius_m = bad;
    expectThrowNaming(cfg, "end_join_radius_m");
    cfg = LaneMapConfig{};
    cfg.max_dash_length_m = bad;
    expectThrowNaming(cfg, "max_dash_length_m");
  }
  LaneMapConfig zero;
  zero.end_join_radius_m = 0.0;
  zero.max_dash_length_m = 0.0;
  EXPECT_NO_THROW({ LaneMap m({}, zero); });
}

TEST(LocalMap, NearestUsesTheMarkingPieceAndType) {
  const auto map = LaneMap::build({{1, MarkingType::Solid, {{0, 0}, {10, 0}}},
                                   {2, MarkingType::Dashed, {{0, 1}, {10, 1}}}});
  LocalMap local;
  local.build(*map, {5, 0}, 20.0, 1.0);
  EXPECT_EQ(local.size(), 22U);
  double d2 = 0.0;
  // Halfway between two DA-LMR points, 0.1 m off the solid line: distance 0.1, not 0.51.
  const int k = local.nearest({4.5, 0.1}, 0.0, MarkingType::Unknown, 0.3, &d2);
  ASSERT_GE(k, 0);
  EXPECT_NEAR(std::sqrt(d2), 0.1, 1e-12);
  // A dashed detection at the same place must go to the dashed line (0.9 m away: none).
  EXPECT_LT(local.nearest({4.5, 0.1}, 0.0, MarkingType::Dashed, 0.3, &d2), 0);
  EXPECT_GE(local.nearest({4.5, 0.8}, 0.0, MarkingType::Dashed, 0.3, &d2), 0);
  std::vector<std::uint32_t> within;
  local.within({0, 0}, 1.5, within);
  EXPECT_EQ(within.size(), 4U);  // (0,0), (1,0), (0,1), (1,1)
}

TEST(LocalMap, NearestWithATangentSkipsACrossingLine) {
  // A lane line along x (y = 0) and a stop line across it at x = 5, from (5, -3) to (5, 0).
  // A detection on the lane line at (5.1, 0.05), tangent along x: the stop line's point at
  // (5, 0) is as near, but across (|cos| = 0): with the tangent test only the lane line's
  // points are candidates, and the match's tangent is along x.
  const auto map = LaneMap::build({{1, MarkingType::Solid, {{0, 0}, {10, 0}}},
                                   {2, MarkingType::Solid, {{5, -3}, {5, 0}}}});
  LocalMap local;
  local.build(*map, {5, 0}, 20.0, 1.0);
  double d2 = 0.0;
  const Eigen::Vector2d along = Eigen::Vector2d::UnitX();
  const int k = local.nearest({5.1, 0.05}, 0.0, MarkingType::Unknown, 0.3, &d2, &along, std::cos(0.5));
  ASSERT_GE(k, 0);
  EXPECT_NEAR(std::abs(local.point(static_cast<std::size_t>(k)).tangent.x()), 1.0, 1e-9);
  EXPECT_NEAR(std::sqrt(d2), 0.05, 1e-9);
  // Only the stop line near the point (far from the lane line): nothing with the test, the
  // stop line without it.
  const Eigen::Vector2d p(5.05, -2.0);
  EXPECT_LT(local.nearest(p, 0.0, MarkingType::Unknown, 0.3, &d2, &along, std::cos(0.5)), 0);
  const int j = local.nearest(p, 0.0, MarkingType::Unknown, 0.3, &d2);
  ASSERT_GE(j, 0);
  EXPECT_NEAR(std::abs(local.point(static_cast<std::size_t>(j)).tangent.y()), 1.0, 1e-9);
}

}  // namespace
}  // namespace lanegeo::core
