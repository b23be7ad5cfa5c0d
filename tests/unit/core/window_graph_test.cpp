#include "lanegeo/core/window_graph.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>

#include "lanegeo/core/gnc_tls.hpp"
#include "lanegeo/core/random.hpp"

namespace lanegeo::core {
namespace {

/// Constant body velocity (1 m per frame forward, 0.02 rad per frame): the motion prior
/// is exactly satisfied, and an odometry that is the truth under a fixed world offset has
/// exactly the true relative motion.
Pose2 truthAt(int k) { return expSE2({1.0 * k, 0.0, 0.02 * k}); }
const Pose2 kOffset{1.0, -0.5, 0.02};

std::vector<GraphLandmark> perfectLandmarks(const Pose2& truth, Xoshiro256ss& rng) {
  std::vector<GraphLandmark> out;
  for (int k = 0; k < 20; ++k) {
    GraphLandmark lm;
    const double x = uniformReal(rng, 3.0, 30.0);
    lm.detection = Eigen::Vector2d(x, uniformReal(rng, -10.0, 10.0));
    lm.landmark = truth.transform(lm.detection);
    lm.covariance = Eigen::Matrix2d::Identity() * 0.05 * 0.05;
    out.push_back(lm);
  }
  return out;
}

/// Point-to-line landmarks on the line y = 0 (normal (0, 1)), detections (3k, 0), k = 1..10,
/// foot points 5 m further along (anywhere along the line), σ 0.05 m.
std::vector<GraphLandmark> landmarksOnTheXAxis() {
  std::vector<GraphLandmark> lms;
  for (int k = 1; k <= 10; ++k) {
    GraphLandmark lm;
    lm.detection = Eigen::Vector2d(3.0 * k, 0.0);
    lm.landmark = Eigen::Vector2d(3.0 * k + 5.0, 0.0);  // anywhere along the line
    lm.normal = Eigen::Vector2d::UnitY();
    lm.covariance = Eigen::Matrix2d::Identity() * 0.05 * 0.05;
    lms.push_back(lm);
  }
  return lms;
}

WindowGraphConfig pointConfig(std::size_t n) {
  WindowGraphConfig c;
  c.window_frames = n;
  c.point_to_line = false;
  c.max_iterations = 20;
  c.max_solver_time_s = 1.0;
  return c;
}

TEST(WindowGraph, RecoversKnownTrajectoryFromPerfectAssociations) {
  WindowGraph g(pointConfig(10));
  Xoshiro256ss rng(2);
  for (int k = 0; k < 25; ++k) {
    const Pose2 odo = kOffset.compose(truthAt(k));
    const std::vector<GraphLandmark> lms = perfectLandmarks(truthAt(k), rng);
    g.addFrame(0.1 * k, odo, odo, lms);
    const GraphSolveSummary s = g.solve();
    ASSERT_TRUE(s.usable);
    EXPECT_EQ(s.landmark_residuals, 20U * std::min<std::size_t>(static_cast<std::size_t>(k) + 1, 10));
    const Pose2 err = truthAt(k).between(g.newestPose());
    if (k == 0) {
      // Alone, the first frame is pulled towards its odometry pose (kOffset away) by its
      // priors (σ 3 m / 0.02 rad and the absolute 75 m / 0.2 rad): to first order the
      // error is (H_lm + H_p)⁻¹ H_p δ, H_lm = Σ JᵀJ / σ², J = [I, (-d_y, d_x)ᵀ] at the truth.
      Eigen::Matrix3d h_lm = Eigen::Matrix3d::Zero();
      for (const GraphLandmark& lm : lms) {
        Eigen::Matrix<double, 2, 3> j;
        j << 1.0, 0.0, -lm.detection.y(), 0.0, 1.0, lm.detection.x();
        h_lm += j.transpose() * j / (0.05 * 0.05);
      }
      const Eigen::Matrix3d h_p =
          Eigen::Vector3d(1.0 / 9.0 + 1.0 / 5625.0, 1.0 / 9.0 + 1.0 / 5625.0, 1.0 / 0.0004 + 1.0 / 0.04).asDiagonal();
      const Eigen::Vector3d predicted = (h_lm + h_p).ldlt().solve(h_p * toVector(kOffset));
      EXPECT_LT((toVector(g.newestPose()) - predicted).norm(), 1e-5) << predicted.transpose();
    }
    EXPECT_LT(err.translation().norm(), k == 0 ? 2e-3 : 1e-3) << "frame " << k;
    EXPECT_LT(std::abs(err.yaw), 1e-4) << "frame " << k;
  }
  EXPECT_EQ(g.size(), 10U);
  // The covariance is positive definite and small (many exact landmarks).
  const Eigen::Matrix3d c = g.newestCovariance();
  EXPECT_GT(c.determinant(), 0.0);
  EXPECT_LT(c(0, 0), 1e-3);
}

TEST(WindowGraph, MarginalisedPriorKeepsTheEstimateWhenFramesLeave) {
  // Landmarks only in the first 3 frames; afterwards odometry only. The odometry is 1.1 m
  // off in absolute terms: if the information of the first frames vanished at the window
  // boundary, the estimate would jump towards the odometry.
  WindowGraph g(pointConfig(5));
  Xoshiro256ss rng(4);
  Pose2 previous_error;
  for (int k = 0; k < 15; ++k) {
    const Pose2 odo = kOffset.compose(truthAt(k));
    std::vector<GraphLandmark> lms;
    if (k < 3) lms = perfectLandmarks(truthAt(k), rng);
    g.addFrame(0.1 * k, odo, k == 0 ? odo : g.newestPose().compose(kOffset.compose(truthAt(k - 1)).between(odo)), lms);
    ASSERT_TRUE(g.solve().usable);
    const Pose2 err = truthAt(k).between(g.newestPose());
    EXPECT_LT(err.translation().norm(), 0.01) << "frame " << k;
    if (k > 0) {
      EXPECT_LT((err.translation() - previous_error.translation()).norm(), 0.005) << "jump at " << k;
    }
    previous_error = err;
  }
}

TEST(WindowGraph, ApplyCorrectionMovesEveryPose) {
  WindowGraph g(pointConfig(5));
  for (int k = 0; k < 3; ++k) g.addFrame(0.1 * k, truthAt(k), truthAt(k), {});
  const Pose2 before = g.pose(1);
  const Pose2 c{2.0, -1.0, 0.1};
  g.applyCorrection(c);
  const Pose2 after = g.pose(1);
  const Pose2 expected = c.compose(before);
  EXPECT_NEAR(after.x, expected.x, 1e-12);
  EXPECT_NEAR(after.y, expected.y, 1e-12);
  EXPECT_NEAR(after.yaw, expected.yaw, 1e-12);
}

// A young window: one frame whose landmarks had held it 5 m from its odometry pose (the
// gauge prior's mean). A re-acquisition confirms the pose (identity correction) and drops
// the landmarks: the prior is re-anchored at the pose, so the solve keeps it. Hand-computed:
// the re-anchored prior (σ 3 m, information 1/9) at x = 0 and the weak absolute prior
// (σ 75 m, 1/5625) at the odometry x = 5 give x = 5 · (1/5625) / (1/9 + 1/5625) = 45/5634.
// (The prior moved with the pose instead would give x ≈ 5: the odometry's bias.)
TEST(WindowGraph, ApplyCorrectionReanchorsThePriorAtTheMovedTrack) {
  WindowGraphConfig cfg;
  cfg.max_iterations = 20;
  cfg.motion_prior_sigma_accel_mps2 = 0.0;
  WindowGraph g(cfg);
  g.addFrame(0.0, Pose2{5.0, 0.0, 0.0}, Pose2{0.0, 0.0, 0.0}, {});
  g.applyCorrection(Pose2{});
  g.solve();
  EXPECT_NEAR(g.pose(0).x, 45.0 / 5634.0, 1e-6);
  EXPECT_NEAR(g.pose(0).y, 0.0, 1e-9);
  // A real move carries the anchor along: 1 m across the road.
  g.applyCorrection(Pose2{0.0, 1.0, 0.0});
  g.solve();
  EXPECT_NEAR(g.pose(0).y, 5625.0 / 5634.0, 1e-6);  // (1/9) / (1/9 + 1/5625)
}

TEST(WindowGraph, PointToPointLandmarkFixesTheAlongTrackCoordinate) {
  // One frame, odometry and initial estimate at the origin (prior sigma 3 m on x, y).
  // Point-to-line landmarks on the line y = 0 (normal (0, 1)), detections (x_k, 0) with
  // x_k = 3, 6, ..., 30: they fix y = 0 and yaw = 0 but say nothing along x. One end landmark:
  // detection (10, 0) seen at world (12, 0), i.e. the vehicle is at x = 2.
  // point_to_point = true: x = 2 * w_lm / (w_lm + w_prior + w_abs) with w_lm = 1/0.05^2 =
  // 400, w_prior = 1/9, w_abs = 1/75^2: x = 800 / 400.1113 = 1.99944.
  // point_to_point = false (point-to-line on the same normal): no x information, x = 0.
  const auto solveWithEnd = [](bool end_point_to_point) {
    WindowGraphConfig cfg;
    cfg.window_frames = 5;
    cfg.point_to_line = true;
    cfg.max_iterations = 20;
    cfg.max_solver_time_s = 1.0;
    WindowGraph g(cfg);
    std::vector<GraphLandmark> lms = landmarksOnTheXAxis();
    GraphLandmark end;
    end.detection = Eigen::Vector2d(10.0, 0.0);
    end.landmark = Eigen::Vector2d(12.0, 0.0);
    end.normal = Eigen::Vector2d::UnitY();
    end.covariance = Eigen::Matrix2d::Identity() * 0.05 * 0.05;
    end.point_to_point = end_point_to_point;
    lms.push_back(end);
    const Pose2 origin{0.0, 0.0, 0.0};
    g.addFrame(0.0, origin, origin, lms);
    const GraphSolveSummary s = g.solve();
    EXPECT_TRUE(s.usable);
    EXPECT_EQ(s.landmark_residuals, 11U);
    return g.newestPose();
  };
  const Pose2 with_end = solveWithEnd(true);
  EXPECT_NEAR(with_end.x, 800.0 / (400.0 + 1.0 / 9.0 + 1.0 / 5625.0), 1e-4);
  EXPECT_NEAR(with_end.y, 0.0, 1e-6);
  EXPECT_NEAR(with_end.yaw, 0.0, 1e-6);
  const Pose2 line_only = solveWithEnd(false);
  EXPECT_NEAR(line_only.x, 0.0, 1e-6);
  EXPECT_NEAR(line_only.y, 0.0, 1e-6);
}


TEST(GncSchedule, StagesUntilTheFinalMu) {
  // ⌈log(2 / 1) / log 1.4⌉ = ⌈2.06⌉ = 3 stages: μ = 1, 1.4, 1.96 (< 2), then μ = 2.744 > 2.
  EXPECT_EQ(gncScheduleStages(1.0, 2.0, 1.4), 3U);
  EXPECT_EQ(gncScheduleStages(0.01, 100.0, 10.0), 4U);  // 0.01, 0.1, 1, 10
  EXPECT_EQ(gncScheduleStages(5.0, 2.0, 1.4), 0U);      // already past the final μ
  EXPECT_EQ(gncScheduleStages(INFINITY, 2.0, 1.4), 0U);
  EXPECT_EQ(gncScheduleStages(1e-300, 1e300, 1.4), kGncMaxStages);
}

TEST(WindowGraph, GncWeightsEndBinaryWithPlantedOutliers) {
  // 20 exact landmarks, 5 outliers 2 m off (40 σ), and one landmark 0.145 m off (2.9 σ, just
  // inside c̄ = 3 σ). Its weight is 1 only once μ ≥ 2.9² / (3² - 2.9²) = 14.3, which the
  // schedule reaches from μ₀ ≈ 9 / (2 · 1600) ≈ 0.003 after about 25 stages of ×1.4 (8 did
  // not): at the end every weight is exactly 0 or 1 and the pose is the inliers' one.
  WindowGraphConfig cfg = pointConfig(5);
  cfg.robust_loss = RobustLoss::GncTls;
  WindowGraph g(cfg);
  Xoshiro256ss rng(8);
  std::vector<GraphLandmark> lms = perfectLandmarks(truthAt(0), rng);
  for (std::size_t k = 0; k < 5; ++k) {
    GraphLandmark bad = lms[k];
    bad.landmark += Eigen::Vector2d(0.0, 2.0);
    lms.push_back(bad);
  }
  GraphLandmark marginal = lms[6];
  marginal.landmark += Eigen::Vector2d(0.145, 0.0);
  lms.push_back(marginal);
  g.addFrame(0.0, truthAt(0), truthAt(0), lms);
  const GraphSolveSummary s = g.solve();
  ASSERT_TRUE(s.usable);
  EXPECT_GT(s.gnc_outer_iterations, 8U);
  EXPECT_LE(s.gnc_outer_iterations, kGncMaxStages + 1);
  const std::vector<GraphLandmark>& w = g.landmarksOf(0);
  ASSERT_EQ(w.size(), 26U);
  for (std::size_t k = 0; k < 20; ++k) EXPECT_EQ(w[k].gnc_weight, 1.0) << k;
  for (std::size_t k = 20; k < 25; ++k) EXPECT_EQ(w[k].gnc_weight, 0.0) << k;
  EXPECT_EQ(w[25].gnc_weight, 1.0);
  EXPECT_LT(truthAt(0).between(g.newestPose()).translation().norm(), 0.01);
}

/// One frame at the origin: 10 point-to-line landmarks on y = 0 (they fix y and yaw, not
/// x), four marking ends saying x = 2 and one wrong end saying x = 3.5 (σ 5 cm each).
Pose2 solveWithWrongEnd(double end_cauchy_scale_sigma) {
  WindowGraphConfig cfg;
  cfg.window_frames = 5;
  cfg.max_iterations = 50;
  cfg.max_solver_time_s = 1.0;
  cfg.end_cauchy_scale_sigma = end_cauchy_scale_sigma;
  WindowGraph g(cfg);
  std::vector<GraphLandmark> lms;
  for (int k = 1; k <= 10; ++k) {
    GraphLandmark lm;
    lm.detection = Eigen::Vector2d(3.0 * k, 0.0);
    lm.landmark = Eigen::Vector2d(3.0 * k + 5.0, 0.0);
    lm.covariance = Eigen::Matrix2d::Identity() * 0.05 * 0.05;
    lms.push_back(lm);
  }
  for (int k = 0; k < 5; ++k) {
    GraphLandmark end;
    end.detection = Eigen::Vector2d(10.0 + 3.0 * k, 0.0);
    end.landmark = end.detection + Eigen::Vector2d(k == 4 ? 3.5 : 2.0, 0.0);
    end.covariance = Eigen::Matrix2d::Identity() * 0.05 * 0.05;
    end.point_to_point = true;
    lms.push_back(end);
  }
  const Pose2 origin{0.0, 0.0, 0.0};
  g.addFrame(0.0, origin, origin, lms);
  EXPECT_TRUE(g.solve().usable);
  return g.newestPose();
}

TEST(WindowGraph, CauchyLossOnEndsKeepsOneWrongEndFromMovingThePose) {
  // No loss: x = mean of the ends = (4 · 2 + 3.5) / 5 = 2.3 (the prior's 1/9 against 5 · 400
  // moves it by 1e-4). Cauchy of scale a = 3 σ: at x ≈ 2 the wrong end (30 σ) has weight
  // 1 / (1 + 30² / 3²) ≈ 0.0099, so x - 2 ≈ 0.0099 · 1.5 / 4.0099 ≈ 0.0037 m.
  const Pose2 plain = solveWithWrongEnd(0.0);
  EXPECT_NEAR(plain.x, 2.3, 0.002);
  const Pose2 robust = solveWithWrongEnd(3.0);
  EXPECT_NEAR(robust.x, 2.0037, 0.001);
  EXPECT_NEAR(robust.y, 0.0, 1e-6);
}

}  // namespace
}  // namespace lanegeo::core

namespace lanegeo::core {
namespace {

TEST(WindowGraph, ASharedMapOffsetWidensTheCovarianceNotTheSolution) {
  // One frame at the origin; point-to-line landmarks on y = 0 (no x information) and marking
  // ends at detection (10, 0): x from the ends against the prior (σ 3 m) and the absolute
  // prior (σ 75 m), each end's solve weight 1 / 0.05² = 400, P = 1/9 + 1/5625. Every end
  // drawn off by σ_m = 0.1 m in x moves x̂ by (its weight / H) times that offset, so
  //   one end:                     σ_x² = 1/H + σ_m² (400 / H)²,           H = 400 + P;
  //   two ends on one map end:     σ_x² = 1/H + σ_m² (800 / H)²,           H = 800 + P;
  //   two ends on two map ends:    σ_x² = 1/H + 2 σ_m² (400 / H)²,         H = 800 + P;
  // x̂ = Σ 400 · 2 / H in every case (the solve does not see σ_m).
  const double p = 1.0 / 9.0 + 1.0 / 5625.0, sm = 0.1;
  const auto solve = [&](std::vector<double> map_x, double sigma_m) {
    WindowGraphConfig cfg;
    cfg.window_frames = 5;
    cfg.max_iterations = 20;
    cfg.end_cauchy_scale_sigma = 0.0;   // plain quadratic: the closed form above holds
    cfg.report_residual_scale = false;  // f = 1
    WindowGraph g(cfg);
    std::vector<GraphLandmark> lms = landmarksOnTheXAxis();
    for (const double mx : map_x) {
      GraphLandmark end;
      end.detection = Eigen::Vector2d(10.0, 0.0);
      end.landmark = Eigen::Vector2d(mx, 0.0);
      end.covariance = Eigen::Matrix2d::Identity() * 0.05 * 0.05;
      end.point_to_point = true;
      end.map_offset_sigma_m = sigma_m;
      lms.push_back(end);
    }
    const Pose2 origin{0.0, 0.0, 0.0};
    g.addFrame(0.0, origin, origin, lms);
    EXPECT_TRUE(g.solve().usable);
    return std::make_pair(g.newestPose(), g.newestCovariance());
  };
  const double h1 = 400.0 + p, h2 = 800.0 + p;
  const auto [x_plain, cov_plain] = solve({12.0}, 0.0);
  const auto [x_one, cov_one] = solve({12.0}, sm);
  EXPECT_NEAR(x_plain.x, 800.0 / h1, 1e-4);
  EXPECT_NEAR(x_one.x, 800.0 / h1, 1e-4);
  EXPECT_NEAR(cov_plain(0, 0), 1.0 / h1, 1e-7);
  EXPECT_NEAR(cov_one(0, 0), 1.0 / h1 + sm * sm * (400.0 / h1) * (400.0 / h1), 1e-6);
  const auto [x_same, cov_same] = solve({12.0, 12.0}, sm);
  EXPECT_NEAR(x_same.x, 1600.0 / h2, 1e-4);
  EXPECT_NEAR(cov_same(0, 0), 1.0 / h2 + sm * sm * (800.0 / h2) * (800.0 / h2), 1e-6);
  const auto [x_two, cov_two] = solve({11.9, 12.1}, sm);  // two map ends, 0.2 m apart
  EXPECT_NEAR(x_two.x, 1600.0 / h2, 1e-4);
  EXPECT_NEAR(cov_two(0, 0), 1.0 / h2 + 2.0 * sm * sm * (400.0 / h2) * (400.0 / h2), 1e-6);
}

TEST(WindowGraph, PublishedCovarianceFollowsTheLineResidualsScale) {
  // One frame at the origin; 20 point-to-line landmarks on y = 0 (normal (0, 1), σ 0.05 m),
  // detections in pairs at x = 3k, y = ±d: the solution is the origin and every whitened
  // residual is ±d / 0.05. The landmarks' noise in the published covariance is their
  // covariance times f = max(0.25, median(r²) / 0.455): for d = 0.1, r² = 4 and
  // f = 4 / 0.455; for d = 0.02, r² = 0.16 and f = 0.16 / 0.455 = 0.352; for d = 0, the floor.
  // By hand: the sandwich H⁻¹ (P + f L) H⁻¹ with L = Σ JᵀJ / σ², J = (0, 1, x_d) for each
  // landmark, P the gauge prior (σ 3 m, 0.02 rad) and the absolute prior (75 m, 0.2 rad),
  // H = P + L.
  const auto solve = [](double d, bool scaled) {
    WindowGraphConfig cfg;
    cfg.window_frames = 5;
    cfg.max_iterations = 20;
    cfg.report_residual_scale = scaled;
    WindowGraph g(cfg);
    std::vector<GraphLandmark> lms;
    for (int k = 1; k <= 10; ++k)
      for (const double y : {d, -d}) {
        GraphLandmark lm;
        lm.detection = Eigen::Vector2d(3.0 * k, y);
        lm.landmark = Eigen::Vector2d(3.0 * k, 0.0);
        lm.normal = Eigen::Vector2d::UnitY();
        lm.covariance = Eigen::Matrix2d::Identity() * 0.05 * 0.05;
        lms.push_back(lm);
      }
    const Pose2 origin{0.0, 0.0, 0.0};
    g.addFrame(0.0, origin, origin, lms);
    EXPECT_TRUE(g.solve().usable);
    EXPECT_NEAR(g.newestPose().y, 0.0, 1e-9);
    return g.newestCovariance();
  };
  const auto byHand = [](double f) {
    const Eigen::Matrix3d p = Eigen::Vector3d(1.0 / 9.0 + 1.0 / 5625.0, 1.0 / 9.0 + 1.0 / 5625.0,
                                              1.0 / 0.0004 + 1.0 / 0.04).asDiagonal();
    Eigen::Matrix3d l = Eigen::Matrix3d::Zero();
    for (int k = 1; k <= 10; ++k) {
      const Eigen::Vector3d j(0.0, 1.0, 3.0 * k);
      l += 2.0 * j * j.transpose() / (0.05 * 0.05);  // two landmarks at each x
    }
    const Eigen::Matrix3d h_inv = (p + l).inverse();
    return Eigen::Matrix3d(h_inv * (p + f * l) * h_inv);
  };
  const Eigen::Matrix3d wide = solve(0.1, true), plain = solve(0.1, false), narrow = solve(0.02, true),
                        exact = solve(0.0, true);
  const auto expectNear = [](const Eigen::Matrix3d& got, const Eigen::Matrix3d& want, const char* what) {
    EXPECT_NEAR(got(1, 1), want(1, 1), 1e-3 * want(1, 1)) << what;
    EXPECT_NEAR(got(2, 2), want(2, 2), 1e-3 * want(2, 2)) << what;
  };
  expectNear(wide, byHand(4.0 / 0.455), "d = 0.1");
  expectNear(plain, byHand(1.0), "unscaled");
  expectNear(narrow, byHand(0.16 / 0.455), "d = 0.02");
  expectNear(exact, byHand(0.25), "residuals 0: the floor");
  EXPECT_GT(wide(1, 1), 8.0 * plain(1, 1));
  EXPECT_LT(exact(1, 1), 0.3 * plain(1, 1));
}

}  // namespace
}  // namespace lanegeo::core
