// Odometry model: global bias and local error statistics, computed by hand from the model.
#include <gtest/gtest.h>

#include <cmath>

#include "lanegeo/sim/odometry_model.hpp"

namespace lanegeo::sim {
namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Straight drive east at 10 m/s, 10 Hz (1 m per frame).
std::vector<core::StampedPose> straightDrive(std::size_t frames) {
  std::vector<core::StampedPose> gt(frames);
  for (std::size_t i = 0; i < frames; ++i) gt[i] = {0.1 * static_cast<double>(i), {static_cast<double>(i), 0.0, 0.0}};
  return gt;
}

struct ErrorStats {
  double ate_m, heading_sd_deg, step_yaw_sd_deg, step_x_sd_m;
};

ErrorStats stats(const std::vector<core::StampedPose>& gt, const std::vector<core::StampedPose>& odo) {
  ErrorStats s{positionRmse(gt, odo), 0.0, 0.0, 0.0};
  const std::size_t n = gt.size();
  double h2 = 0.0, y2 = 0.0, x2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    h2 += std::pow(core::normalizeAngle(odo[i].pose.yaw - gt[i].pose.yaw), 2);
    if (i == 0) continue;
    const double dyaw = core::normalizeAngle(odo[i].pose.yaw - odo[i - 1].pose.yaw);
    y2 += dyaw * dyaw;  // the true yaw does not change
    const double dx = (odo[i].pose.x - odo[i - 1].pose.x) - 1.0;
    x2 += dx * dx;
  }
  s.heading_sd_deg = std::sqrt(h2 / static_cast<double>(n)) / kDeg;
  s.step_yaw_sd_deg = std::sqrt(y2 / static_cast<double>(n - 1)) / kDeg;
  s.step_x_sd_m = std::sqrt(x2 / static_cast<double>(n - 1));
  return s;
}

TEST(Odometry, DefaultModelMatchesTheHandComputedStatistics) {
  // 1e5 s (~1100 tau). phi = exp(-0.1 / 90), 1 - phi^2 = 2.2198e-3.
  const auto gt = straightDrive(1000000);
  Rng rng(3, 0);
  const auto odo = simulateOdometry(gt, OdometryNoiseConfig{}, rng);
  ASSERT_EQ(odo.size(), gt.size());
  for (std::size_t i = 0; i < gt.size(); i += 1000) EXPECT_EQ(odo[i].stamp, gt[i].stamp);
  const double one_minus_phi2 = 1.0 - std::exp(-0.2 / 90.0);
  const ErrorStats s = stats(gt, odo);
  // ATE^2 = 2 (2.5^2 + local 0.005^2 / (1 - phi^2)) = 2 (6.25 + 0.0113) -> 3.54 m.
  EXPECT_NEAR(s.ate_m, std::sqrt(2.0 * (6.25 + 2.5e-5 / one_minus_phi2)), 0.12 * 3.54);
  // Heading: 0.4 deg bias and 0.03 deg / sqrt(1 - phi^2) local -> sqrt(0.16 + 0.405) = 0.75 deg.
  EXPECT_NEAR(s.heading_sd_deg, std::sqrt(0.16 + 0.0009 / one_minus_phi2), 0.12 * 0.75);
  // Frame to frame: bias increment 0.4 sqrt(1 - phi^2) = 0.0188 deg and 0.03 deg local.
  EXPECT_NEAR(s.step_yaw_sd_deg, std::sqrt(0.0009 + 0.16 * one_minus_phi2), 0.002);
  // Along x: bias increment 2.5 sqrt(1 - phi^2) = 0.1178 m and 0.005 m local per 1 m.
  EXPECT_NEAR(s.step_x_sd_m, std::sqrt(6.25 * one_minus_phi2 + 2.5e-5), 0.003);
}

TEST(Odometry, LocalNoiseAloneIsHalfAPercentOfTheDistancePerFrame) {
  OdometryNoiseConfig c;
  c.bias_translation_sigma_m = 0.0;
  c.bias_heading_sigma_deg = 0.0;
  const auto gt = straightDrive(400000);
  Rng rng(4, 0);
  const ErrorStats s = stats(gt, simulateOdometry(gt, c, rng));
  EXPECT_NEAR(s.step_x_sd_m, 0.005, 0.0002);
  EXPECT_NEAR(s.step_yaw_sd_deg, 0.03, 0.001);
  // Stationary: 0.005 / sqrt(1 - phi^2) = 0.106 m per axis.
  EXPECT_NEAR(s.ate_m, std::sqrt(2.0) * 0.005 / std::sqrt(1.0 - std::exp(-0.2 / 90.0)), 0.2 * 0.15);
}

TEST(Odometry, StandingStillHasNoTranslationNoise) {
  std::vector<core::StampedPose> gt(100);
  for (std::size_t i = 0; i < gt.size(); ++i) gt[i] = {0.1 * static_cast<double>(i), {5.0, 5.0, 1.0}};
  OdometryNoiseConfig c;
  c.bias_translation_sigma_m = 0.0;
  c.bias_heading_sigma_deg = 0.0;
  Rng rng(5, 0);
  const auto odo = simulateOdometry(gt, c, rng);
  for (const auto& p : odo) {
    EXPECT_DOUBLE_EQ(p.pose.x, 5.0);
    EXPECT_DOUBLE_EQ(p.pose.y, 5.0);
  }
}

TEST(Odometry, CoarserBiasUpdatesKeepSigmaButSmoothTheFrames) {
  // Knots every 1 s: between knots the bias moves 2.5 sqrt(1 - exp(-2/90)) / 10 = 0.0370 m
  // per frame (instead of 0.1178 m when it steps every frame).
  OdometryNoiseConfig c;
  c.bias_update_period_s = 1.0;
  const auto gt = straightDrive(1000000);
  Rng rng(6, 0);
  const ErrorStats s = stats(gt, simulateOdometry(gt, c, rng));
  EXPECT_NEAR(s.ate_m, 3.54, 0.12 * 3.54);
  EXPECT_NEAR(s.step_x_sd_m, std::sqrt(std::pow(2.5 * std::sqrt(1.0 - std::exp(-2.0 / 90.0)) / 10.0, 2) + 2.5e-5), 0.002);
}

TEST(Odometry, RejectsBadConfig) {
  OdometryNoiseConfig c;
  c.bias_translation_correlation_time_s = 0.0;
  Rng rng(1, 0);
  EXPECT_THROW(simulateOdometry(straightDrive(10), c, rng), std::invalid_argument);
  EXPECT_THROW(positionRmse(straightDrive(3), straightDrive(4)), std::invalid_argument);
}

}  // namespace
}  // namespace lanegeo::sim
