#include "lanegeo/core/lane_map.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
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
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-50, 50);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector2d c(u(rng), u(rng));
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

}  // namespace
}  // namespace lanegeo::core
