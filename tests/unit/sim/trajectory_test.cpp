// Speed profile and ground-truth sampling: limits, acceleration bounds, curves, stops.
#include <gtest/gtest.h>

#include <cmath>

#include "lanegeo/sim/trajectory.hpp"

namespace lanegeo::sim {
namespace {

PlannedRoute straightRoute(double length_m, std::uint64_t lane_id) {
  PlannedRoute r;
  for (int k = 0; k <= 10; ++k) r.path.emplace_back(length_m * k / 10.0, 0.0);
  r.segment_lane_ids.assign(10, lane_id);
  r.length_m = length_m;
  return r;
}

TEST(Trajectory, StraightLaneAcceleratesCruisesAndBrakes) {
  SpeedProfileConfig c;
  const std::unordered_map<std::uint64_t, double> limits{{1, 10.0}};
  const Trajectory t = timeTrajectory(straightRoute(1000.0, 1), c, limits, 10.0, 100.0, 1);
  // 0 -> 10 m/s at 1.5 m/s^2: 6.67 s, 33.3 m; 10 -> 0 at 2 m/s^2: 5 s, 25 m; cruise 94.17 s.
  const double expected_s = 10.0 / 1.5 + 5.0 + (1000.0 - 100.0 / 3.0 - 25.0) / 10.0;
  EXPECT_NEAR(t.duration_s, expected_s, 0.2);
  ASSERT_EQ(t.poses.size(), static_cast<std::size_t>(std::floor(t.duration_s * 10.0 + 1e-9)) + 1);
  for (std::size_t k = 0; k < t.poses.size(); ++k) {
    EXPECT_DOUBLE_EQ(t.poses[k].stamp, 100.0 + 0.1 * static_cast<double>(k));
    EXPECT_NEAR(t.poses[k].pose.y, 0.0, 1e-9);
    EXPECT_NEAR(t.poses[k].pose.yaw, 0.0, 1e-9);
    EXPECT_LE(t.speed_mps[k], 10.0 + 1e-9);
  }
  for (std::size_t k = 2; k < t.poses.size(); ++k) {
    const double v1 = (t.poses[k - 1].pose.x - t.poses[k - 2].pose.x) / 0.1;
    const double v2 = (t.poses[k].pose.x - t.poses[k - 1].pose.x) / 0.1;
    EXPECT_GE(v2, -1e-9);
    EXPECT_LE((v2 - v1) / 0.1, 1.5 + 0.15);
    EXPECT_GE((v2 - v1) / 0.1, -2.0 - 0.2);
  }
  EXPECT_NEAR(t.poses.front().pose.x, 0.0, 1e-12);
  EXPECT_NEAR(t.poses.back().pose.x, 1000.0, 0.05);
}

TEST(Trajectory, CurveSpeedRespectsLateralAcceleration) {
  // Circle of radius 20 m: v <= sqrt(2 m/s^2 * 20 m) = 6.32 m/s although the limit is 13.9.
  PlannedRoute r;
  for (int k = 0; k <= 2000; ++k) {
    const double a = 2.0 * 3.14159265358979323846 * k / 400.0;
    r.path.emplace_back(20.0 * std::sin(a), 20.0 - 20.0 * std::cos(a));
  }
  r.segment_lane_ids.assign(r.path.size() - 1, 0);
  r.length_m = 0.0;
  for (std::size_t k = 1; k < r.path.size(); ++k) r.length_m += (r.path[k] - r.path[k - 1]).norm();
  const Trajectory t = timeTrajectory(r, SpeedProfileConfig{}, {}, 10.0, 0.0, 1);
  double vmax = 0.0;
  for (double v : t.speed_mps) vmax = std::max(vmax, v);
  EXPECT_LE(vmax, std::sqrt(2.0 * 20.0) * 1.03);
  EXPECT_GE(vmax, std::sqrt(2.0 * 20.0) * 0.9);
  // The yaw follows the tangent: heading = arc angle.
  for (std::size_t k = 1; k + 1 < t.poses.size(); k += 50) {
    const double a = std::atan2(t.poses[k].pose.x, 20.0 - t.poses[k].pose.y);
    EXPECT_NEAR(core::normalizeAngle(t.poses[k].pose.yaw - a), 0.0, 0.03);
  }
}

TEST(Trajectory, JunctionStopHoldsThePose) {
  PlannedRoute r = straightRoute(400.0, 0);
  r.junction_s_m = {200.0};
  SpeedProfileConfig c;
  c.junction_stop_probability = 1.0;
  c.junction_stop_min_s = 3.0;
  c.junction_stop_max_s = 3.0;
  const Trajectory t = timeTrajectory(r, c, {}, 10.0, 0.0, 1);
  EXPECT_EQ(t.junction_stops, 1);
  int still = 0;
  for (std::size_t k = 1; k < t.poses.size(); ++k) {
    if (std::abs(t.poses[k].pose.x - 200.0) < 1e-6 && std::abs(t.poses[k - 1].pose.x - 200.0) < 1e-6) ++still;
  }
  EXPECT_GE(still, 29);  // 3 s at 10 Hz
  EXPECT_LE(still, 31);
}

}  // namespace
}  // namespace lanegeo::sim
