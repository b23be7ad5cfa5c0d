// The window's own solver (graph.solver dense_lm, window_graph_dense.cpp) against Ceres on the
// same windows, and its allocations: none per solve once the window is full. The global
// operator new of this executable counts (the test's own replacement, below).
#include <gtest/gtest.h>

#include "counting_new.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <string>
#include <vector>

#include "lanegeo/core/random.hpp"
#include "lanegeo/core/window_graph.hpp"

namespace lanegeo::core {
namespace {

/// A drive of 1 m and 0.01 rad per frame; odometry = truth under a world offset plus noise.
Pose2 truthAt(int k) { return expSE2({1.0 * k, 0.0, 0.01 * k}); }

/// Frame k's landmarks: 12 point-to-line detections on lines of random direction, 5 cm
/// noise; two marking ends; with `outliers`, one line landmark 2 m off and one end 1.5 m off.
std::vector<GraphLandmark> noisyLandmarks(int k, bool outliers, Xoshiro256ss& rng) {
  const Pose2 truth = truthAt(k);
  std::vector<GraphLandmark> out;
  for (int i = 0; i < 14; ++i) {
    GraphLandmark lm;
    lm.detection = Eigen::Vector2d(uniformReal(rng, 2.0, 30.0), uniformReal(rng, -8.0, 8.0));
    const Eigen::Vector2d noise(0.05 * standardNormal(rng), 0.05 * standardNormal(rng));
    const double a = uniformReal(rng, -3.14159, 3.14159);
    lm.normal = Eigen::Vector2d(std::cos(a), std::sin(a));
    // The foot point anywhere along the line through the (noisy) true point.
    const Eigen::Vector2d along(-lm.normal.y(), lm.normal.x());
    lm.landmark = truth.transform(lm.detection) + noise + uniformReal(rng, -2.0, 2.0) * along;
    lm.covariance = Eigen::Matrix2d::Identity() * 0.05 * 0.05;
    lm.point_to_point = i >= 12;
    if (lm.point_to_point) lm.landmark = truth.transform(lm.detection) + noise;
    out.push_back(lm);
  }
  if (outliers) {
    out[0].landmark += 2.0 * out[0].normal;
    out[13].landmark += Eigen::Vector2d(1.5, 0.0);
  }
  return out;
}

struct DriveRun {
  std::vector<Pose2> newest;
  std::vector<Eigen::Matrix3d> covariance;
  std::vector<double> cost;
  std::vector<bool> usable;
};

/// 30 frames; each frame starts at the odometry (not at the solver's last estimate), so that
/// with window_frames ≥ 30 (nothing marginalised) both solvers face the very same problems.
DriveRun drive(WindowGraphConfig cfg, WindowSolver solver, bool outliers) {
  cfg.solver = solver;
  WindowGraph g(cfg);
  Xoshiro256ss rng(5);
  const Pose2 offset{1.2, -0.7, 0.015};
  DriveRun run;
  for (int k = 0; k < 30; ++k) {
    const Pose2 odo = offset.compose(truthAt(k)).compose(Pose2{0.01 * standardNormal(rng), 0.0, 0.0});
    g.addFrame(0.1 * k, odo, odo, noisyLandmarks(k, outliers, rng));
    const GraphSolveSummary s = g.solve();
    run.newest.push_back(g.newestPose());
    run.covariance.push_back(g.newestCovariance());
    run.cost.push_back(s.final_cost);
    run.usable.push_back(s.usable);
  }
  return run;
}

void expectSameTrajectory(const DriveRun& a, const DriveRun& b, double tol_m, double tol_rad, const std::string& what) {
  ASSERT_EQ(a.newest.size(), b.newest.size());
  for (std::size_t k = 0; k < a.newest.size(); ++k) {
    EXPECT_TRUE(a.usable[k]) << what << " frame " << k;
    EXPECT_TRUE(b.usable[k]) << what << " frame " << k;
    EXPECT_NEAR(a.newest[k].x, b.newest[k].x, tol_m) << what << " frame " << k;
    EXPECT_NEAR(a.newest[k].y, b.newest[k].y, tol_m) << what << " frame " << k;
    EXPECT_NEAR(normalizeAngle(a.newest[k].yaw - b.newest[k].yaw), 0.0, tol_rad) << what << " frame " << k;
    // The covariance is evaluated at the solution: the same to its first digits.
    EXPECT_NEAR(a.covariance[k](0, 0), b.covariance[k](0, 0), 1e-2 * b.covariance[k](0, 0)) << what << " frame " << k;
  }
}

TEST(WindowGraphDense, ItReachesCeresMinimumWithEveryLoss) {
  // The same problems (nothing marginalised), both solvers up to 50 iterations: the dense
  // solver's cost is never above Ceres' by more than Ceres' own stopping tolerance (|ΔF| / F
  // ≤ 1e-6 per step), and the poses agree to what that tolerance leaves (≈ 0.1 mm on the
  // quadratic cost: ½ δᵀHδ ≈ 1e-6 F; up to 1.4 mm on DCS' flat cost, measured).
  // Every loss at the default motion prior (forward 2 m/s², sideways 0.5 m/s²), and again at
  // the one σ of 1 m/s² these problems were first written with. Not GNC-TLS at the default:
  // there the two solvers' 1e-6 differences flip a truncated landmark at frame 8 of 30 and
  // the dense solver ends in another local minimum of the non-convex cost, 1.9 % above
  // Ceres' (238.4 against 233.9; README.md, "Tracking: the motion prior split"). GNC-TLS is
  // a baseline (the `gnc` preset), not the default path.
  struct Case { RobustLoss loss; double forward, sideways; };
  const std::vector<Case> cases = {
      {RobustLoss::None, 2.0, 0.5},   {RobustLoss::Huber, 2.0, 0.5}, {RobustLoss::Dcs, 2.0, 0.5},
      {RobustLoss::None, 1.0, 0.0},   {RobustLoss::Huber, 1.0, 0.0}, {RobustLoss::Dcs, 1.0, 0.0},
      {RobustLoss::GncTls, 1.0, 0.0}};
  for (const Case& c : cases) {
    const RobustLoss loss = c.loss;
    WindowGraphConfig cfg;
    cfg.window_frames = 30;
    cfg.max_iterations = 50;
    cfg.robust_loss = loss;
    cfg.motion_prior_sigma_accel_mps2 = c.forward;
    cfg.motion_prior_sigma_lateral_mps2 = c.sideways;
    // The published covariance's residual scale is a median of the residuals: the two
    // solvers' millimetre differences under a robust loss move it by a few per cent, which
    // says nothing about the solvers. Compared without it.
    cfg.report_residual_scale = false;
    const bool outliers = loss != RobustLoss::None;
    const DriveRun dense = drive(cfg, WindowSolver::DenseLm, outliers);
    const DriveRun ceres = drive(cfg, WindowSolver::Ceres, outliers);
    const std::string what = "loss " + std::to_string(static_cast<int>(loss)) + " motion prior " +
                             std::to_string(c.forward) + " / " + std::to_string(c.sideways);
    expectSameTrajectory(dense, ceres, loss == RobustLoss::None ? 3e-4 : 2e-3, 1e-4, what);
    for (std::size_t k = 0; k < dense.cost.size(); ++k)
      EXPECT_LE(dense.cost[k], ceres.cost[k] * (1.0 + 1e-5)) << what << " frame " << k;
  }
}

TEST(WindowGraphDense, AtTheDefaultsWithinAMillimetreOfCeres) {
  // The defaults: a window of 10 frames (marginalised at the solutions), 6 iterations.
  const WindowGraphConfig cfg;
  expectSameTrajectory(drive(cfg, WindowSolver::DenseLm, false), drive(cfg, WindowSolver::Ceres, false), 1e-3, 1e-4,
                       "defaults");
}

TEST(WindowGraphDense, SolvesOfAFullWindowAllocateNothing) {
  // Solves (and the covariance after each) on a window that has been full for a while.
  // Ceres, as the counter's check: it builds its problem anew every solve.
  for (const WindowSolver solver : {WindowSolver::DenseLm, WindowSolver::Ceres}) {
    WindowGraphConfig cfg;
    cfg.solver = solver;
    WindowGraph g(cfg);
    Xoshiro256ss rng(9);
    std::size_t in_solves = 0;
    for (int k = 0; k < 25; ++k) {
      const Pose2 odo = truthAt(k);
      g.addFrame(0.1 * k, odo, odo, noisyLandmarks(k, true, rng));
      const std::size_t before = counting::allocations();
      const GraphSolveSummary s = g.solve();
      ASSERT_TRUE(s.usable);
      if (k >= 12) in_solves += counting::allocations() - before;
    }
    if (solver == WindowSolver::DenseLm) {
      EXPECT_EQ(in_solves, 0U);
    } else {
      EXPECT_GT(in_solves, 13U * 100U);
    }
  }
}

}  // namespace
}  // namespace lanegeo::core
