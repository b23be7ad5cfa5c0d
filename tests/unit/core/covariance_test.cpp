#include "lanegeo/core/covariance.hpp"

#include <gtest/gtest.h>

namespace lanegeo::core {
namespace {

TEST(CorrectionWindow, FillValueWhileTooFewSamples) {
  CovarianceConfig cfg;
  CorrectionWindow w;
  w.push({0.1, 0.0, 0.0}, cfg.window_frames);
  const Eigen::Matrix3d c = w.covariance(cfg);
  EXPECT_DOUBLE_EQ(c(0, 0), cfg.initial_sigma_xy_m * cfg.initial_sigma_xy_m);
  EXPECT_DOUBLE_EQ(c(2, 2), cfg.initial_sigma_yaw_rad * cfg.initial_sigma_yaw_rad);
  EXPECT_DOUBLE_EQ(c(0, 1), 0.0);
}

TEST(CorrectionWindow, ConstantWindowEqualsTheFloor) {
  CovarianceConfig cfg;
  CorrectionWindow w;
  for (int k = 0; k < 12; ++k) w.push({0.3, -0.2, 0.01}, cfg.window_frames);
  EXPECT_EQ(w.size(), cfg.window_frames);  // bounded by W
  const Eigen::Matrix3d c = w.covariance(cfg);
  const Eigen::Vector3d floor(cfg.floor_sigma_xy_m * cfg.floor_sigma_xy_m,
                              cfg.floor_sigma_xy_m * cfg.floor_sigma_xy_m,
                              cfg.floor_sigma_yaw_rad * cfg.floor_sigma_yaw_rad);
  EXPECT_NEAR((c - Eigen::Matrix3d(floor.asDiagonal())).norm(), 0.0, 1e-15);
}

TEST(CorrectionWindow, KnownSpreadEqualsSampleCovariance) {
  CovarianceConfig cfg;
  cfg.window_frames = 4;
  CorrectionWindow w;
  // x: 0, 1, 2, 3 -> mean 1.5, var (2.25 + 0.25 + 0.25 + 2.25) / 3 = 5/3;
  // y = -x -> var 5/3, cov(x, y) = -5/3; yaw: 0, 0.1, 0, 0.1 -> var 0.01/3;
  // cov(x, yaw) = Σ (x - 1.5)(yaw - 0.05) / 3 = (0.075 - 0.025 - 0.025 + 0.075) / 3 = 0.1/3.
  w.push({0.0, 0.0, 0.0}, 4);
  w.push({1.0, -1.0, 0.1}, 4);
  w.push({2.0, -2.0, 0.0}, 4);
  w.push({3.0, -3.0, 0.1}, 4);
  const Eigen::Matrix3d c = w.covariance(cfg);
  EXPECT_NEAR(c(0, 0), 5.0 / 3.0, 1e-12);
  EXPECT_NEAR(c(1, 1), 5.0 / 3.0, 1e-12);
  EXPECT_NEAR(c(0, 1), -5.0 / 3.0, 1e-12);
  EXPECT_NEAR(c(2, 2), 0.01 / 3.0, 1e-12);
  EXPECT_NEAR(c(0, 2), 0.1 / 3.0, 1e-12);
  EXPECT_NEAR(c(2, 0), c(0, 2), 0.0);
}

TEST(Eq11Jacobian, MatchesFiniteDifferences) {
  const Eigen::Vector2d d(12.0, -3.5);
  const double theta = 0.7;
  const auto f = [&](const Eigen::Vector3d& x) {  // Eq. 10
    return Eigen::Vector2d(d.x() * std::cos(x.z()) - d.y() * std::sin(x.z()) + x.x(),
                           d.x() * std::sin(x.z()) + d.y() * std::cos(x.z()) + x.y());
  };
  const Eigen::Vector3d x0(1.0, 2.0, theta);
  Eigen::Matrix<double, 2, 3> num;
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d h = Eigen::Vector3d::Zero();
    h(k) = 1e-6;
    num.col(k) = (f(x0 + h) - f(x0 - h)) / 2e-6;
  }
  EXPECT_NEAR((detectionJacobian(d, theta) - num).norm(), 0.0, 1e-7);
}

TEST(Eq12Propagation, YawUncertaintyGrowsWithRange) {
  Eigen::Matrix3d sigma = Eigen::Matrix3d::Zero();
  sigma(2, 2) = 0.01 * 0.01;  // yaw only
  const Eigen::Matrix2d near = propagateCovariance({5.0, 0.0}, 0.0, sigma, 0.0);
  const Eigen::Matrix2d far = propagateCovariance({25.0, 0.0}, 0.0, sigma, 0.0);
  // J col 3 at θ = 0: (-y, x) = (0, x): lateral variance x² σ_θ².
  EXPECT_NEAR(near(1, 1), 25.0 * 1e-4, 1e-15);
  EXPECT_NEAR(far(1, 1), 625.0 * 1e-4, 1e-15);
  EXPECT_NEAR(far(0, 0), 0.0, 1e-15);
  const Eigen::Matrix2d with_noise = propagateCovariance({5.0, 0.0}, 0.0, sigma, 0.05);
  EXPECT_NEAR(with_noise(0, 0), 0.0025, 1e-15);
}


TEST(WorldLandmarkCovariance, RotatesByThePredictedYawNotTheCorrectedOne) {
  // Hand case: only Δx of the correction is uncertain (σ 0.5 m), detection at the vehicle
  // origin (J = [I 0]), predicted yaw 0, correction yaw 90°. The world point is
  // w = t̄ + R(θ̄)(Δt + R(Δθ) d) = t̄ + Δt: Δx moves it along world x, whatever Δθ is.
  // Rotating by θ̄ + Δθ = 90° would put the uncertainty on world y instead.
  const double kPi = 3.14159265358979323846;
  const Eigen::Matrix3d sigma = Eigen::Vector3d(0.25, 0.0, 0.0).asDiagonal();
  const Eigen::Matrix2d c =
      worldLandmarkCovariance(0.0, Pose2{0.0, 0.0, kPi / 2.0}, Eigen::Vector2d::Zero(), sigma, 0.05);
  EXPECT_NEAR(c(0, 0), 0.25 + 0.0025, 1e-12);
  EXPECT_NEAR(c(1, 1), 0.0025, 1e-12);
  EXPECT_NEAR(c(0, 1), 0.0, 1e-12);
}

TEST(WorldLandmarkCovariance, EqualsFiniteDifferencePropagationThroughTheComposition) {
  // Generic case: w(ΔT) = (x̄ ⊕ ΔT)·d, its Jacobian by central differences, Cov = Jw Σ Jwᵀ + σ².
  const Pose2 predicted{12.0, -3.0, 0.7};
  const Pose2 correction{0.4, -0.3, 0.25};
  const Eigen::Vector2d d(15.0, 4.0);
  Eigen::Matrix3d sigma;
  sigma << 0.09, 0.01, 0.002, 0.01, 0.04, -0.001, 0.002, -0.001, 0.0004;
  Eigen::Matrix<double, 2, 3> jw;
  const double h = 1e-6;
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d step = Eigen::Vector3d::Zero();
    step[k] = h;
    const auto at = [&](const Eigen::Vector3d& dt) {
      const Pose2 c{correction.x + dt.x(), correction.y + dt.y(), correction.yaw + dt.z()};
      return predicted.compose(c).transform(d);
    };
    jw.col(k) = (at(step) - at(-step)) / (2.0 * h);
  }
  const Eigen::Matrix2d expected = jw * sigma * jw.transpose() + 0.05 * 0.05 * Eigen::Matrix2d::Identity();
  const Eigen::Matrix2d got = worldLandmarkCovariance(predicted.yaw, correction, d, sigma, 0.05);
  EXPECT_LT((got - expected).norm(), 1e-6 * expected.norm()) << got << "\n" << expected;
  // The rotation of the corrected yaw (the former code) is off by 2.8e-3 m² here, over a
  // thousand times the agreement required above.
  const Eigen::Matrix2d r = Pose2{0.0, 0.0, predicted.yaw + correction.yaw}.rotation();
  const Eigen::Matrix2d wrong = r * propagateCovariance(d, correction.yaw, sigma, 0.05) * r.transpose();
  EXPECT_GT((wrong - expected).norm(), 1e-3);
}

}  // namespace
}  // namespace lanegeo::core
