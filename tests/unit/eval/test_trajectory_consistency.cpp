// Lateral / longitudinal errors, the longest lateral excursion, NEES and the 95 % ellipse
// share, on trajectories with hand-computed errors and covariances.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "lanegeo/eval/covariance_consistency.hpp"
#include "lanegeo/eval/trajectory_errors.hpp"

namespace lanegeo::eval {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Ground truth driving north (yaw π/2) at 1 m per 0.1 s; the estimate is it plus the
/// world-frame errors given.
struct Pair {
  std::vector<core::StampedPose> gt, est;
};
Pair northWith(const std::vector<Eigen::Vector2d>& errors) {
  Pair p;
  for (std::size_t i = 0; i < errors.size(); ++i) {
    const double y = static_cast<double>(i), t = 0.1 * static_cast<double>(i);
    p.gt.push_back({t, {0.0, y, kPi / 2}});
    p.est.push_back({t, {errors[i].x(), y + errors[i].y(), kPi / 2}});
  }
  return p;
}

TEST(TrajectoryConsistency, ErrorsProjectedOnTheGroundTruthHeading) {
  // Heading north: along = +y, left = −x. So longitudinal = e_y, lateral = −e_x.
  //   e (0.3, 0.4): lon 0.4, lat −0.3;  e (−0.6, 0): lon 0, lat 0.6;
  //   e (−0.7, 0.2): lon 0.2, lat 0.7;  e (0, −0.8): lon −0.8, lat 0.
  const Pair p = northWith({{0.3, 0.4}, {-0.6, 0.0}, {-0.7, 0.2}, {0.0, -0.8}});
  const TrajectoryErrors e = evaluateTrajectory(p.est, p.gt);
  ASSERT_EQ(e.frames.size(), 4U);
  EXPECT_NEAR(e.frames[0].longitudinal_error_m, 0.4, 1e-12);
  EXPECT_NEAR(e.frames[0].lateral_error_m, -0.3, 1e-12);
  EXPECT_NEAR(e.frames[2].lateral_error_m, 0.7, 1e-12);
  EXPECT_NEAR(e.lateral_rmse_m, std::sqrt((0.09 + 0.36 + 0.49 + 0.0) / 4.0), 1e-12);
  EXPECT_NEAR(e.longitudinal_rmse_m, std::sqrt((0.16 + 0.0 + 0.04 + 0.64) / 4.0), 1e-12);
  // |lat| > 0.5 on frames 1 and 2: from 0.1 s to frame 3 (back inside) at 0.3 s.
  EXPECT_NEAR(e.longest_lateral_excursion_s, 0.2, 1e-12);
  // lat² + lon² = position error² on every frame.
  EXPECT_NEAR(e.lateral_rmse_m * e.lateral_rmse_m + e.longitudinal_rmse_m * e.longitudinal_rmse_m,
              e.ate_rmse_m * e.ate_rmse_m, 1e-12);
  // Without covariances there is no consistency figure.
  EXPECT_TRUE(std::isnan(e.nees_mean));
  EXPECT_TRUE(std::isnan(e.ellipse95_share));
  EXPECT_TRUE(std::isnan(e.frames[0].nees));
}

TEST(TrajectoryConsistency, LongestExcursionTakesTheLongestRunAndOneReachingTheEnd) {
  // lat = −e_x: outside on frames 1, then 3-5 (till the end): 0.1 s and 0.5 − 0.3 = 0.2 s.
  const Pair p = northWith({{0, 0}, {0.6, 0}, {0, 0}, {-0.9, 0}, {0.51, 0}, {-2.0, 0}});
  EXPECT_NEAR(evaluateTrajectory(p.est, p.gt).longest_lateral_excursion_s, 0.2, 1e-12);
  // Nothing over the threshold: 0; a stricter threshold finds the 0.51 m frame too.
  EXPECT_EQ(evaluateTrajectory(northWith({{0.4, 0}, {0.49, 3.0}}).est,
                               northWith({{0.4, 0}, {0.49, 3.0}}).gt)
                .longest_lateral_excursion_s,
            0.0);
  MatchConfig strict;
  strict.lateral_excursion_threshold_m = 0.05;
  const Pair q = northWith({{0.4, 0}, {0.49, 0}, {0.0, 0}});
  EXPECT_NEAR(evaluateTrajectory(q.est, q.gt, strict).longest_lateral_excursion_s, 0.2, 1e-12);
}

TEST(TrajectoryConsistency, NeesAndEllipseShareWithADiagonalCovariance) {
  // P = diag(0.04, 0.01) (σx 0.2 m, σy 0.1 m): NEES = ex²/0.04 + ey²/0.01:
  //   (0.2, 0) → 1; (0, 0.2) → 4; (0.4, 0.1) → 4 + 1 = 5; (0.4, 0.2) → 4 + 4 = 8 (> 5.991).
  const Pair p = northWith({{0.2, 0.0}, {0.0, 0.2}, {0.4, 0.1}, {0.4, 0.2}});
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  cov(0, 0) = 0.04;
  cov(1, 1) = 0.01;
  cov(2, 2) = 123.0;  // yaw: not part of the position NEES
  const std::vector<Eigen::Matrix3d> covs(4, cov);
  const TrajectoryErrors e = evaluateTrajectory(p.est, covs, p.gt);
  EXPECT_NEAR(e.frames[0].nees, 1.0, 1e-12);
  EXPECT_NEAR(e.frames[1].nees, 4.0, 1e-12);
  EXPECT_NEAR(e.frames[2].nees, 5.0, 1e-12);
  EXPECT_NEAR(e.frames[3].nees, 8.0, 1e-12);
  EXPECT_NEAR(e.nees_mean, 18.0 / 4.0, 1e-12);
  EXPECT_DOUBLE_EQ(e.ellipse95_share, 0.75);
}

TEST(TrajectoryConsistency, NeesUsesTheOffDiagonalTerm) {
  // P = [[2, 1], [1, 2]], P⁻¹ = [[2, −1], [−1, 2]] / 3:
  //   e (1, 1) → (2 − 1 − 1 + 2) / 3 = 2/3;  e (1, −1) → (2 + 1 + 1 + 2) / 3 = 2.
  Eigen::Matrix2d p;
  p << 2.0, 1.0, 1.0, 2.0;
  EXPECT_NEAR(positionNees({1.0, 1.0}, p), 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(positionNees({1.0, -1.0}, p), 2.0, 1e-12);
  EXPECT_TRUE(insideEllipse95(5.99));
  EXPECT_FALSE(insideEllipse95(5.992));
  EXPECT_NEAR(kChiSquare2Dof95, -2.0 * std::log(0.05), 1e-12);
}

TEST(TrajectoryConsistency, AnUnusableCovarianceNeverCountsAsConsistent) {
  Eigen::Matrix2d indefinite;
  indefinite << 1.0, 2.0, 2.0, 1.0;  // det −3
  EXPECT_TRUE(std::isinf(positionNees({0.0, 0.0}, indefinite)));
  EXPECT_TRUE(std::isinf(positionNees({0.1, 0.0}, Eigen::Matrix2d::Zero())));
  Eigen::Matrix2d nan = Eigen::Matrix2d::Identity();
  nan(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isinf(positionNees({0.1, 0.0}, nan)));

  const Pair p = northWith({{0.0, 0.0}, {0.1, 0.0}});
  std::vector<Eigen::Matrix3d> covs(2, Eigen::Matrix3d::Identity());
  covs[1].topLeftCorner<2, 2>() = indefinite;
  const TrajectoryErrors e = evaluateTrajectory(p.est, covs, p.gt);
  EXPECT_DOUBLE_EQ(e.ellipse95_share, 0.5);
  EXPECT_TRUE(std::isinf(e.nees_mean));
  EXPECT_THROW(evaluateTrajectory(p.est, std::vector<Eigen::Matrix3d>(1), p.gt),
               std::invalid_argument);
}

}  // namespace
}  // namespace lanegeo::eval
