#include "lanegeo/core/polyline.hpp"

#include <gtest/gtest.h>

#include "lanegeo/core/da_lmr.hpp"

namespace lanegeo::core {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Resample, FixedStepAndRemainderRule) {
  const Polyline2 l{{0.0, 0.0}, {10.0, 0.0}};
  const Polyline2 r = resamplePolyline(l, 1.0, 1000);
  ASSERT_EQ(r.size(), 11U);
  for (std::size_t i = 0; i < r.size(); ++i) EXPECT_NEAR(r[i].x(), static_cast<double>(i), 1e-12);
  // 10.4 m at 1 m: remainder 0.4 < 0.5 -> end point not appended; 10.6 m -> appended.
  EXPECT_EQ(resamplePolyline({{0.0, 0.0}, {10.4, 0.0}}, 1.0, 1000).size(), 11U);
  const Polyline2 r2 = resamplePolyline({{0.0, 0.0}, {10.6, 0.0}}, 1.0, 1000);
  ASSERT_EQ(r2.size(), 12U);
  EXPECT_NEAR(r2.back().x(), 10.6, 1e-12);
}

TEST(Resample, FollowsCornersAndRespectsCap) {
  const Polyline2 l{{0.0, 0.0}, {1.5, 0.0}, {1.5, 1.5}};
  const Polyline2 r = resamplePolyline(l, 1.0, 1000);
  ASSERT_EQ(r.size(), 4U);  // s = 0, 1, 2 and the end point (remainder 1.0)
  EXPECT_NEAR((r[2] - Eigen::Vector2d(1.5, 0.5)).norm(), 0.0, 1e-12);
  EXPECT_EQ(resamplePolyline({{0.0, 0.0}, {100.0, 0.0}}, 1.0, 7).size(), 7U);
  EXPECT_TRUE(resamplePolyline(l, 0.0, 10).empty());  // invalid step: nothing
}

TEST(DeltaAngles, SquareHasQuarterTurnsAtCorners) {
  // Counter-clockwise square walked 0 -> 1 -> 2 -> 3 -> 0: +π/2 at every inner vertex.
  const Polyline2 sq{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
  const std::vector<double> s = signedDeltaAngles(sq);
  ASSERT_EQ(s.size(), 5U);
  EXPECT_DOUBLE_EQ(s[0], 0.0);
  EXPECT_DOUBLE_EQ(s[4], 0.0);
  for (int i = 1; i <= 3; ++i) EXPECT_NEAR(s[static_cast<std::size_t>(i)], kPi / 2, 1e-12);
  // Clockwise: -π/2, absolute values equal.
  const Polyline2 cw{{0, 0}, {0, 1}, {1, 1}, {1, 0}};
  const std::vector<double> c = signedDeltaAngles(cw);
  EXPECT_NEAR(c[1], -kPi / 2, 1e-12);
  EXPECT_NEAR(absoluteDeltaAngles(cw)[1], kPi / 2, 1e-12);
}

TEST(DeltaAngles, StraightLineIsZeroAndReversalIsPi) {
  for (const double a : absoluteDeltaAngles({{0, 0}, {1, 1}, {2, 2}, {3, 3}})) EXPECT_NEAR(a, 0.0, 1e-12);
  EXPECT_NEAR(absoluteDeltaAngles({{0, 0}, {1, 0}, {0, 0.0}})[1], kPi, 1e-12);
}

TEST(CleanPolyline, DropsNonFiniteAndDuplicates) {
  const Polyline2 in{{0, 0}, {0, 0}, {NAN, 1}, {1, 0}, {1.0 + 1e-4, 0}, {INFINITY, 0}, {2, 0}};
  const CleanedPolyline c = cleanPolyline(in, 0.01);
  ASSERT_EQ(c.points.size(), 3U);
  EXPECT_EQ(c.dropped_non_finite, 2U);
  EXPECT_EQ(c.dropped_duplicates, 2U);
  EXPECT_NEAR(polylineLength(c.points), 2.0, 1e-12);
}

TEST(Tangents, CentralDifferenceAndEnds) {
  const std::vector<Eigen::Vector2d> t = polylineTangents({{0, 0}, {1, 0}, {1, 1}});
  EXPECT_NEAR((t[0] - Eigen::Vector2d(1, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((t[1] - Eigen::Vector2d(1, 1).normalized()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((t[2] - Eigen::Vector2d(0, 1)).norm(), 0.0, 1e-12);
}

TEST(DaLmr, ThirdCoordinateIsWeightedAbsoluteDeltaAngle) {
  DalmrConfig cfg;
  cfg.resample_step_m = 1.0;
  cfg.delta_angle_weight_m_per_rad = 2.0;
  const std::vector<DalmrPoint> p =
      dalmrPoints({{0, 0}, {2, 0}, {2, -2}}, 7, cfg, 100, MarkingType::Dashed);
  ASSERT_EQ(p.size(), 5U);
  EXPECT_NEAR(p[2].weighted_delta_angle_m, 2.0 * kPi / 2, 1e-12);  // the corner, clockwise
  EXPECT_NEAR(p[1].weighted_delta_angle_m, 0.0, 1e-12);
  EXPECT_EQ(p[3].polyline, 7U);
  EXPECT_EQ(p[3].type, MarkingType::Dashed);
  EXPECT_TRUE(typesCompatible(MarkingType::Unknown, MarkingType::Solid));
  EXPECT_FALSE(typesCompatible(MarkingType::Dashed, MarkingType::Solid));
}

}  // namespace
}  // namespace lanegeo::core
