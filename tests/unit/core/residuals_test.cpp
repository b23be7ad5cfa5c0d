#include "lanegeo/core/residuals.hpp"

#include <ceres/gradient_checker.h>
#include <gtest/gtest.h>

#include <cmath>

#include <memory>

#include "lanegeo/core/gnc_tls.hpp"
#include "lanegeo/core/se2.hpp"

namespace lanegeo::core {
namespace {

void expectGradientsMatch(const ceres::CostFunction& cost, const std::vector<const double*>& params) {
  const std::vector<const ceres::Manifold*>* no_manifolds = nullptr;
  ceres::NumericDiffOptions opts;
  ceres::GradientChecker checker(&cost, no_manifolds, opts);
  ceres::GradientChecker::ProbeResults results;
  EXPECT_TRUE(checker.Probe(params.data(), 1e-6, &results)) << results.error_log;
}

TEST(PointToLineResidual, ValueByHandAndGradient) {
  // Detection (2, 0) at pose (1, 1, 90°) lands at (1, 3); line y = 2.5, normal (0, 1):
  // residual (3 - 2.5) / 0.1 = 5.
  PointToLineResidual cost({2.0, 0.0}, {0.0, 2.5}, {0.0, 1.0}, 0.1);
  const double x[3] = {1.0, 1.0, 1.5707963267948966};
  const double* params[1] = {x};
  double r = 0.0;
  ASSERT_TRUE(cost.Evaluate(params, &r, nullptr));
  EXPECT_NEAR(r, 5.0, 1e-9);
  const double x2[3] = {0.3, -2.0, 0.4};
  expectGradientsMatch(cost, {x2});
}

TEST(PointToPointResidual, WhitenedByTheCovarianceAndGradient) {
  Eigen::Matrix2d cov;
  cov << 0.04, 0.0, 0.0, 0.01;  // σ = 0.2 m along x, 0.1 m along y
  PointToPointResidual cost({1.0, 0.0}, {1.2, 0.3}, cov);
  const double x[3] = {0.0, 0.0, 0.0};
  const double* params[1] = {x};
  double r[2];
  ASSERT_TRUE(cost.Evaluate(params, r, nullptr));
  EXPECT_NEAR(r[0], -0.2 / 0.2, 1e-12);
  EXPECT_NEAR(r[1], -0.3 / 0.1, 1e-12);
  Eigen::Matrix2d full;
  full << 0.05, 0.02, 0.02, 0.03;
  PointToPointResidual cost2({4.0, -1.0}, {2.0, 1.0}, full);
  const double x2[3] = {0.5, 0.2, -0.3};
  expectGradientsMatch(cost2, {x2});
}

TEST(OdometryResidual, ZeroAtTheOdometryAndGradient) {
  const Pose2 a{1.0, 2.0, 0.3}, b{4.0, 3.0, 0.5};
  std::unique_ptr<ceres::CostFunction> cost(
      OdometryResidual::wrap(OdometryResidual::fromSigmas(a.between(b).translation(), a.between(b).yaw, 0.1, 0.01)));
  const double xa[3] = {a.x, a.y, a.yaw}, xb[3] = {b.x, b.y, b.yaw};
  const double* params[2] = {xa, xb};
  double r[6];
  ASSERT_TRUE(cost->Evaluate(params, r, nullptr));
  for (const double v : r) EXPECT_NEAR(v, 0.0, 1e-12);
  // Translate b by 0.1 m along a's x axis: r_t = (0.1 / σ_t, 0) = (1, 0).
  const double xb2[3] = {b.x + 0.1 * std::cos(a.yaw), b.y + 0.1 * std::sin(a.yaw), b.yaw};
  const double* params2[2] = {xa, xb2};
  ASSERT_TRUE(cost->Evaluate(params2, r, nullptr));
  EXPECT_NEAR(r[0], 1.0, 1e-9);
  EXPECT_NEAR(r[1], 0.0, 1e-9);
  const double xc[3] = {0.9, 2.3, 0.1}, xd[3] = {3.0, 3.5, 0.9};
  expectGradientsMatch(*cost, {xc, xd});
}

TEST(NonholonomicResidual, ZeroOnAnArcSidewaysSpeedOverSigmaAndGradient) {
  // Two poses on a circle of radius 20 m about the origin, heading along it (a steady
  // turn): the chord points along the mid-heading, so nothing goes sideways.
  const double r0 = 20.0, a0 = 0.1, a1 = 0.25;
  const double xa[3] = {r0 * std::cos(a0), r0 * std::sin(a0), a0 + 1.5707963267948966};
  const double xb[3] = {r0 * std::cos(a1), r0 * std::sin(a1), a1 + 1.5707963267948966};
  std::unique_ptr<ceres::CostFunction> cost(NonholonomicResidual::wrap(NonholonomicResidual(0.1, 0.2)));
  const double* params[2] = {xa, xb};
  double r = 1.0;
  ASSERT_TRUE(cost->Evaluate(params, &r, nullptr));
  EXPECT_NEAR(r, 0.0, 1e-12);
  // Heading along x, a step of 1 m forward and 0.1 m to the left in 0.1 s: a sideways
  // speed of 1 m/s, 5 σ of 0.2 m/s.
  const double xc[3] = {0.0, 0.0, 0.0}, xd[3] = {1.0, 0.1, 0.0};
  const double* params2[2] = {xc, xd};
  ASSERT_TRUE(cost->Evaluate(params2, &r, nullptr));
  EXPECT_NEAR(r, 0.1 / (0.2 * 0.1), 1e-12);
  const double xe[3] = {0.9, 2.3, 0.1}, xf[3] = {3.0, 3.5, 0.9};
  expectGradientsMatch(*cost, {xe, xf});
}

TEST(PosePriorResidual, WrapsYawAndGradient) {
  std::unique_ptr<ceres::CostFunction> cost(
      PosePriorResidual::create({0.0, 0.0, 3.1}, Eigen::Matrix3d::Identity() * 100.0));
  const double x[3] = {0.0, 0.0, -3.1};  // 0.083 rad away across the ±π seam
  const double* params[1] = {x};
  double r[3];
  ASSERT_TRUE(cost->Evaluate(params, r, nullptr));
  EXPECT_NEAR(r[2], 10.0 * (2 * 3.14159265358979323846 - 6.2), 1e-9);
  const double x2[3] = {0.4, -0.2, 2.0};
  expectGradientsMatch(*cost, {x2});
}

TEST(MotionPriorResidual, ZeroAtConstantVelocityAndGradient) {
  std::unique_ptr<ceres::CostFunction> cost(MotionPriorResidual::wrap(MotionPriorResidual(0.1, 0.1, 0.5, 0.25)));
  const double a[3] = {0.0, 0.0, 0.0}, b[3] = {1.0, 0.0, 0.0}, c[3] = {2.0, 0.0, 0.0};
  const double* params[3] = {a, b, c};
  double r[2];
  ASSERT_TRUE(cost->Evaluate(params, r, nullptr));
  EXPECT_NEAR(r[0], 0.0, 1e-12);
  EXPECT_NEAR(r[1], 0.0, 1e-12);
  const double c2[3] = {2.1, 0.0, 0.0};  // Δv = 1 m/s; σ_v = 0.5 · 0.1 -> r = 20
  const double* params2[3] = {a, b, c2};
  ASSERT_TRUE(cost->Evaluate(params2, r, nullptr));
  EXPECT_NEAR(r[0], 20.0, 1e-9);
  EXPECT_NEAR(r[1], 0.0, 1e-12);
  // Sideways: frame b heads +x, c lies 0.1 m to its left -> Δv_y = 1 m/s, σ_v = 0.25 · 0.1.
  const double c3[3] = {2.0, 0.1, 0.0};
  const double* params3[3] = {a, b, c3};
  ASSERT_TRUE(cost->Evaluate(params3, r, nullptr));
  EXPECT_NEAR(r[0], 0.0, 1e-12);
  EXPECT_NEAR(r[1], 40.0, 1e-9);
  // A steady turn: the same speed and yaw rate in every frame's own axes -> no residual.
  const double yaw = 0.05, step = 1.0;
  const double t0[3] = {0.0, 0.0, 0.0};
  const double t1[3] = {step * std::cos(yaw / 2), step * std::sin(yaw / 2), yaw};
  const double t2[3] = {t1[0] + step * std::cos(1.5 * yaw), t1[1] + step * std::sin(1.5 * yaw), 2 * yaw};
  const double* turn[3] = {t0, t1, t2};
  ASSERT_TRUE(cost->Evaluate(turn, r, nullptr));
  EXPECT_NEAR(r[0], 0.0, 1e-9);
  EXPECT_NEAR(r[1], 0.0, 1e-9);
  const double p[3] = {0.1, 0.2, 0.3}, q[3] = {1.2, 0.7, 0.35}, s[3] = {2.1, 1.3, 0.5};
  expectGradientsMatch(*cost, {p, q, s});
}

TEST(DcsLoss, MatchesScalingAndFiniteDifferences) {
  const DcsLoss loss(1.0);
  double rho[3];
  loss.Evaluate(0.5, rho);  // inside Φ: plain least squares
  EXPECT_DOUBLE_EQ(rho[0], 0.5);
  EXPECT_DOUBLE_EQ(rho[1], 1.0);
  loss.Evaluate(3.0, rho);  // s = min(1, 2Φ/(Φ+χ²)) = 0.5 -> weight s² = 0.25
  EXPECT_NEAR(rho[1], 0.25, 1e-12);
  EXPECT_NEAR(rho[0], 3.0 - 4.0 / 4.0, 1e-12);
  for (const double s : {1.5, 3.0, 10.0}) {
    double lo[3], hi[3];
    loss.Evaluate(s - 1e-6, lo);
    loss.Evaluate(s + 1e-6, hi);
    loss.Evaluate(s, rho);
    EXPECT_NEAR((hi[0] - lo[0]) / 2e-6, rho[1], 1e-6);
    EXPECT_NEAR((hi[1] - lo[1]) / 2e-6, rho[2], 1e-6);
  }
  double at[3], just_above[3];  // continuous at s = Φ
  loss.Evaluate(1.0, at);
  loss.Evaluate(1.0 + 1e-9, just_above);
  EXPECT_NEAR(at[0], just_above[0], 1e-8);
  EXPECT_NEAR(at[1], just_above[1], 1e-6);
}

TEST(GncTls, WeightsByHand) {
  const double c2 = 9.0;  // c̄ = 3
  EXPECT_NEAR(gncInitialMu(100.0, c2), 9.0 / 191.0, 1e-15);
  EXPECT_TRUE(std::isinf(gncInitialMu(4.0, c2)));
  const double mu = 1.0;  // band: r² in [4.5, 18]
  EXPECT_DOUBLE_EQ(gncTlsWeight(4.0, c2, mu), 1.0);
  EXPECT_DOUBLE_EQ(gncTlsWeight(20.0, c2, mu), 0.0);
  EXPECT_NEAR(gncTlsWeight(9.0, c2, mu), 3.0 * std::sqrt(2.0) / 3.0 - 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(gncTlsWeight(8.0, c2, INFINITY), 1.0);
  EXPECT_DOUBLE_EQ(gncTlsWeight(10.0, c2, INFINITY), 0.0);
}

}  // namespace
}  // namespace lanegeo::core
