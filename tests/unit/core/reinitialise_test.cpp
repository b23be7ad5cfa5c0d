// Localizer::reinitialise (initial_pose.hpp): a track started around a given pose (ROS 2
// `initialpose`) searches the given covariance's area while INITIALIZING, holds the given
// position along a road where nothing observes it to within that area (a cold start is at
// the odometry's bias there), corrects an across-track error within that area, then
// follows the normal rules.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>

#include "core_test_scenes.hpp"
#include "lanegeo/core/localizer.hpp"

namespace lanegeo::core {
namespace {

using test::line;

/// Three solid lines along x (y = -3.5, 0, 3.5): nothing fixes the position along the road.
std::vector<MapMarking> plainRoad() {
  return {{1, MarkingType::Solid, line({-500.0, -3.5}, {500.0, -3.5}, 2.0)},
          {2, MarkingType::Solid, line({-500.0, 3.5}, {500.0, 3.5}, 2.0)},
          {3, MarkingType::Solid, line({-500.0, 0.0}, {500.0, 0.0}, 2.0)}};
}

// The right lane at 10 m/s, 10 Hz; the odometry is the truth shifted by 2.5 m along and
// 0.8 m across the road.
const Pose2 kBias{2.5, 0.8, 0.0};
Pose2 truthAt(int k) { return {-400.0 + 1.0 * k, -1.75, 0.0}; }
Pose2 priorAt(int k) { return {truthAt(k).x + kBias.x, truthAt(k).y + kBias.y, 0.0}; }

Frame frameAt(const std::vector<MapMarking>& map, int k, Xoshiro256ss& rng) {
  Frame f;
  f.stamp = 0.1 * k;
  f.prior = priorAt(k);
  f.markings = test::detect(map, truthAt(k), 0.05, rng);
  return f;
}

InitialPose givenAt(int k, const Pose2& pose, double sigma_xy, double sigma_yaw) {
  InitialPose p;
  p.pose = pose;
  p.covariance = Eigen::Vector3d(sigma_xy * sigma_xy, sigma_xy * sigma_xy, sigma_yaw * sigma_yaw).asDiagonal();
  p.odometry = priorAt(k);
  return p;
}

TEST(Reinitialise, SearchAreaIsTheCovarianceInTheVehicleFrameClamped) {
  InitialPose p;
  p.pose = {10.0, 20.0, 0.5 * test::kPi};  // heading along world y
  p.covariance = Eigen::Vector3d(4.0, 0.25, 1.0).asDiagonal();  // σ_x 2 m, σ_y 0.5 m (world), σ_yaw 1 rad
  const SearchArea a = initialPoseSearchArea(p, InitialPoseSearch{});
  EXPECT_NEAR(a.x_m, 1.5, 1e-12);   // forward = world y: 3 · 0.5 m
  EXPECT_NEAR(a.y_m, 6.0, 1e-12);   // left = world -x: 3 · 2 m
  EXPECT_NEAR(a.yaw_rad, 0.8, 1e-12);  // 3 rad clamped to max_yaw_rad
  p.covariance.setZero();             // RViz may send zeros: the minimum area
  const SearchArea z = initialPoseSearchArea(p, InitialPoseSearch{});
  EXPECT_DOUBLE_EQ(z.x_m, 0.5);
  EXPECT_DOUBLE_EQ(z.y_m, 0.5);
  EXPECT_DOUBLE_EQ(z.yaw_rad, 0.02);
}

TEST(Reinitialise, UnusablePosesAreRefusedAndChangeNothing) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  InitialPose p;
  p.pose.x = nan;
  EXPECT_EQ(initialPoseProblem(p), "pose is not finite");
  Localizer loc;
  EXPECT_FALSE(loc.reinitialise(p));
  p = InitialPose{};
  p.covariance(0, 1) = nan;
  EXPECT_EQ(initialPoseProblem(p), "covariance is not finite");
  InitialPoseSearch bad;
  bad.sigmas = 0.0;
  EXPECT_THROW(loc.reinitialise(InitialPose{}, bad), std::invalid_argument);
}

TEST(Reinitialise, GivenPoseHoldsAlongTrackWhereAColdStartIsAtTheBias) {
  const auto map = plainRoad();
  const auto lane_map = std::make_shared<LaneMap>(map);
  Xoshiro256ss rng(7);
  Localizer loc(presetConfig("self_tuning_cov"), 3), cold(presetConfig("self_tuning_cov"), 3);
  loc.setMap(lane_map);
  cold.setMap(lane_map);
  for (int k = 0; k < 30; ++k) {  // a track of its own first: it is forgotten
    const Frame f = frameAt(map, k, rng);
    loc.process(f);
    cold.process(f);
  }
  // The truth at frame 29 with σ 0.3 m, 0.05 rad; the next frame is placed by the odometry.
  ASSERT_TRUE(loc.reinitialise(givenAt(29, truthAt(29), 0.3, 0.05)));
  EXPECT_EQ(loc.state(), TrackingState::Initializing);
  double worst_along = 0.0, cold_along = 0.0;
  bool tracking = false;
  for (int k = 30; k < 90; ++k) {
    const Frame f = frameAt(map, k, rng);
    const Estimate e = loc.process(f);
    const Estimate c = cold.process(f);
    ASSERT_TRUE(e.frame_used) << e.reason;
    if (k == 30) {
      EXPECT_TRUE(e.reinitialised);
      EXPECT_NE(e.reason.find("re-initialised around the given pose"), std::string::npos) << e.reason;
      EXPECT_NEAR(e.search_area.x_m, 0.9, 1e-12);  // 3 · 0.3 m
      EXPECT_NEAR(e.search_area.y_m, 0.9, 1e-12);
      EXPECT_NEAR(e.search_area.yaw_rad, 0.15, 1e-12);  // 3 · 0.05 rad
      // The re-acquisition scan over that area accepts at once: every near-best
      // hypothesis lies within distinct_m of the best (the area is smaller than that).
      EXPECT_NE(e.reason.find("state INITIALIZING -> TRACKING"), std::string::npos) << e.reason;
    } else {
      EXPECT_FALSE(e.reinitialised);
    }
    if (e.state == TrackingState::Initializing) {
      EXPECT_NEAR(e.search_area.x_m, 0.9, 1e-12) << "frame " << k;
      EXPECT_NE(e.reason.find("given pose"), std::string::npos) << e.reason;
    }
    if (e.state == TrackingState::Tracking && k > 30) {
      tracking = true;
      EXPECT_EQ(e.reason.find("given pose"), std::string::npos) << e.reason;
    }
    worst_along = std::max(worst_along, std::abs(e.pose.x - truthAt(k).x));
    EXPECT_LT(std::abs(e.pose.y - truthAt(k).y), 0.2) << "frame " << k;
    if (k >= 60) cold_along = std::max(cold_along, std::abs(c.pose.x - truthAt(k).x));
  }
  std::cout << "along-track error: given pose " << worst_along << " m, cold start " << cold_along << " m\n";
  EXPECT_TRUE(tracking);
  // Nothing observes the position along this road: it stays where the scan put it, within
  // the given area (±0.9 m) and the detections' noise, where a cold start is at the bias.
  EXPECT_LT(worst_along, 0.9 + 0.15);
  EXPECT_GT(cold_along, 2.0);  // the odometry's bias, what the given pose avoids
}

TEST(Reinitialise, AcrossTrackErrorWithinTheGivenAreaIsCorrected) {
  const auto map = plainRoad();
  const auto lane_map = std::make_shared<LaneMap>(map);
  Xoshiro256ss rng(11);
  Localizer loc(presetConfig("self_tuning_cov"), 3);
  loc.setMap(lane_map);
  // Given 1.2 m left of the truth (within the lane), σ 1 m: searched ±3 m across.
  const Pose2 off{truthAt(0).x, truthAt(0).y + 1.2, 0.0};
  ASSERT_TRUE(loc.reinitialise(givenAt(0, off, 1.0, 0.05)));
  double last_across = 1e9;
  for (int k = 1; k < 60; ++k) {
    const Estimate e = loc.process(frameAt(map, k, rng));
    ASSERT_TRUE(e.frame_used) << e.reason;
    if (k == 1) {
      EXPECT_NEAR(e.search_area.y_m, 3.0, 1e-12);
    }
    last_across = std::abs(e.pose.y - truthAt(k).y);
  }
  EXPECT_LT(last_across, 0.15);
  EXPECT_EQ(loc.state(), TrackingState::Tracking);
}

}  // namespace
}  // namespace lanegeo::core
