#include <gtest/gtest.h>

#include <cmath>

#include "lanegeo/eval/pose_interpolation.hpp"

namespace lanegeo::eval {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<core::StampedPose> twoPoses() {
  return {{10.0, {0.0, 0.0, 0.0}}, {11.0, {10.0, -4.0, 0.5}}};
}

TEST(PoseInterpolation, LinearInTimeBetweenBracketingPoses) {
  const auto r = interpolatePose(twoPoses(), 10.25);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r.pose.x, 2.5, 1e-12);
  EXPECT_NEAR(r.pose.y, -1.0, 1e-12);
  EXPECT_NEAR(r.pose.yaw, 0.125, 1e-12);
}

TEST(PoseInterpolation, ExactStampsReturnThePoseItself) {
  const auto traj = twoPoses();
  EXPECT_NEAR(interpolatePose(traj, 10.0).pose.x, 0.0, 1e-12);
  const auto last = interpolatePose(traj, 11.0);
  ASSERT_TRUE(last.ok());
  EXPECT_NEAR(last.pose.x, 10.0, 1e-12);
  EXPECT_NEAR(last.pose.yaw, 0.5, 1e-12);
}

TEST(PoseInterpolation, YawTakesTheShorterArcAcrossPi) {
  // 3.0 rad → −3.0 rad is a 0.283 rad turn through π, not 6 rad the other way.
  const std::vector<core::StampedPose> traj{{0.0, {0, 0, 3.0}}, {1.0, {0, 0, -3.0}}};
  const auto r = interpolatePose(traj, 0.5);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(std::abs(r.pose.yaw), kPi, 1e-9);
  const auto q = interpolatePose(traj, 0.25);
  EXPECT_NEAR(q.pose.yaw, 3.0 + 0.25 * (2 * kPi - 6.0), 1e-9);
}

TEST(PoseInterpolation, OutsideTheTrajectoryOnlyWithinTheExtrapolationTolerance) {
  const auto traj = twoPoses();
  PoseInterpolationConfig cfg;
  cfg.max_extrapolation_s = 0.05;
  const auto held = interpolatePose(traj, 11.04, cfg);
  ASSERT_TRUE(held.ok());
  EXPECT_NEAR(held.pose.x, 10.0, 1e-12);  // the last pose is held, not extrapolated
  EXPECT_EQ(interpolatePose(traj, 11.06, cfg).status, InterpolationStatus::AfterEnd);
  EXPECT_EQ(interpolatePose(traj, 9.9, cfg).status, InterpolationStatus::BeforeStart);
  EXPECT_EQ(interpolatePose({}, 1.0, cfg).status, InterpolationStatus::Empty);
}

TEST(PoseInterpolation, RefusesToBridgeLongGaps) {
  PoseInterpolationConfig cfg;
  cfg.max_gap_s = 0.5;
  EXPECT_EQ(interpolatePose(twoPoses(), 10.5, cfg).status, InterpolationStatus::GapTooLong);
  cfg.max_gap_s = 1.0;
  EXPECT_TRUE(interpolatePose(twoPoses(), 10.5, cfg).ok());
}

TEST(PoseInterpolation, FindsTheRightSegmentInALongTrajectory) {
  std::vector<core::StampedPose> traj;
  for (int i = 0; i < 100; ++i) traj.push_back({0.1 * i, {1.0 * i * i, 0.0, 0.0}});
  const auto r = interpolatePose(traj, 4.25);  // between i = 42 (1764) and 43 (1849)
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r.pose.x, 1764.0 + 0.5 * 85.0, 1e-6);
}

}  // namespace
}  // namespace lanegeo::eval
