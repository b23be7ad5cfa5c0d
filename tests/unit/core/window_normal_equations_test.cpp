// detail::NormalEquations (lib/core/src/window_normal_equations.hpp): H = J̃ᵀJ̃ and b = J̃ᵀr̃
// of the window's factors accumulated directly must equal what Ceres' Problem::Evaluate
// gives for one residual block per factor with the same losses (its Jacobian and residuals
// after its loss correction), for every robust loss the presets use.
#include "window_normal_equations.hpp"
#include "window_factors.hpp"

#include <gtest/gtest.h>

#include <memory>

#include <Eigen/Eigenvalues>

#include <vector>

#include "lanegeo/core/line_set_residual.hpp"
#include "lanegeo/core/random.hpp"

namespace lanegeo::core::detail {
namespace {

/// H and b of `problem` over `params` from Ceres' sparse Jacobian and residuals.
void ceresNormalEquations(ceres::Problem& problem, const std::vector<double*>& params, Eigen::MatrixXd& h,
                          Eigen::VectorXd& b) {
  ceres::Problem::EvaluateOptions eo;
  eo.parameter_blocks = params;
  std::vector<double> r;
  ceres::CRSMatrix j;
  problem.Evaluate(eo, nullptr, &r, nullptr, &j);
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(j.num_rows, j.num_cols);
  for (int row = 0; row < j.num_rows; ++row)
    for (int k = j.rows[static_cast<std::size_t>(row)]; k < j.rows[static_cast<std::size_t>(row) + 1]; ++k)
      dense(row, j.cols[static_cast<std::size_t>(k)]) = j.values[static_cast<std::size_t>(k)];
  h = dense.transpose() * dense;
  b = dense.transpose() * Eigen::Map<const Eigen::VectorXd>(r.data(), static_cast<Eigen::Index>(r.size()));
}

std::vector<GraphLandmark> frameLandmarks(Xoshiro256ss& rng, const Eigen::Vector3d& x) {
  std::vector<GraphLandmark> lms;
  const Pose2 pose = fromVector(x);
  for (int i = 0; i < 8; ++i) {
    GraphLandmark lm;
    lm.detection = Eigen::Vector2d(uniformReal(rng, 2.0, 30.0), i % 2 == 0 ? 1.75 : -1.75);
    // Off the pose by up to 0.4 m (some deep in the losses' tails), noisy normals.
    lm.landmark = pose.transform(lm.detection) + Eigen::Vector2d(uniformReal(rng, -0.4, 0.4), uniformReal(rng, -0.4, 0.4));
    lm.normal = Eigen::Vector2d(uniformReal(rng, -0.2, 0.2), 1.0).normalized();
    lm.covariance << uniformReal(rng, 0.01, 0.03), 0.004, 0.004, uniformReal(rng, 0.005, 0.02);
    lm.point_to_point = i >= 6;  // two marking ends
    lm.gnc_weight = 0.25 * (i % 4);
    lms.push_back(lm);
  }
  return lms;
}

class NormalEquationsTest : public ::testing::TestWithParam<RobustLoss> {};

TEST_P(NormalEquationsTest, EqualCeresEvaluationOfTheSameFactors) {
  WindowGraphConfig c;
  c.robust_loss = GetParam();
  c.huber_delta_sigma = 1.0;  // small scales: the tails matter at these residuals
  c.dcs_phi = 0.5;
  c.end_cauchy_scale_sigma = 1.0;
  Xoshiro256ss rng(11);
  std::vector<Eigen::Vector3d> x = {{100.0, 50.0, 0.3}, {101.2, 50.5, 0.31}, {102.3, 51.1, 0.33}};
  const std::vector<double> stamps = {0.0, 0.1, 0.2};
  std::vector<std::vector<GraphLandmark>> lms;
  for (const Eigen::Vector3d& xk : x) lms.push_back(frameLandmarks(rng, xk));
  const Eigen::Vector3d prior_mean(99.9, 50.2, 0.29 + 2.0 * M_PI);  // the yaw wraps
  Eigen::Matrix3d prior_info;
  prior_info << 40.0, 5.0, 0.0, 5.0, 30.0, 1.0, 0.0, 1.0, 900.0;
  const OdometryResidual odo01 = OdometryResidual::fromSigmas({1.25, 0.1}, 0.012, 0.1, 0.002);
  const OdometryResidual odo12 = OdometryResidual::fromSigmas({1.2, 0.15}, 0.018, 0.1, 0.002);
  const MotionPriorResidual motion(0.1, 0.1, 2.0, 0.5);
  const NonholonomicResidual sideways01(0.1, 0.2), sideways12(0.1, 0.2);  // closed form against Ceres' autodiff

  {
    ceres::Problem::Options po;
    po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(po);
    std::vector<LandmarkLoss> losses;
    losses.reserve(3 * lms[0].size());
    problem.AddResidualBlock(PosePriorResidual::create(prior_mean, prior_info), nullptr, x[0].data());
    for (std::size_t k = 0; k < 3; ++k)
      for (const GraphLandmark& lm : lms[k]) {
        const Eigen::Matrix2d cov = lm.covariance;
        ceres::CostFunction* cost =
            lm.point_to_point ? static_cast<ceres::CostFunction*>(new PointToPointResidual(lm.detection, lm.landmark, cov))
                              : new PointToLineResidual(lm.detection, lm.landmark, lm.normal,
                                                        std::sqrt(lm.normal.normalized().dot(cov * lm.normal.normalized())));
        problem.AddResidualBlock(cost, losses.emplace_back(lm, c).get(), x[k].data());
      }
    problem.AddResidualBlock(OdometryResidual::wrap(odo01), nullptr, x[0].data(), x[1].data());
    problem.AddResidualBlock(OdometryResidual::wrap(odo12), nullptr, x[1].data(), x[2].data());
    problem.AddResidualBlock(MotionPriorResidual::wrap(motion), nullptr, x[0].data(), x[1].data(), x[2].data());
    problem.AddResidualBlock(NonholonomicResidual::wrap(sideways01), nullptr, x[0].data(), x[1].data());
    problem.AddResidualBlock(NonholonomicResidual::wrap(sideways12), nullptr, x[1].data(), x[2].data());
    Eigen::MatrixXd h_ceres;
    Eigen::VectorXd b_ceres;
    ceresNormalEquations(problem, {x[0].data(), x[1].data(), x[2].data()}, h_ceres, b_ceres);

    Eigen::MatrixXd h;
    Eigen::VectorXd b;
    NormalEquations ne(3, h, &b);
    ne.addPosePrior(0, prior_mean, prior_info, x[0]);
    for (Eigen::Index k = 0; k < 3; ++k) addLandmarks(ne, k, lms[static_cast<std::size_t>(k)], c, x[static_cast<std::size_t>(k)]);
    addOdometry(ne, 0, odo01, x[0], x[1]);
    addOdometry(ne, 1, odo12, x[1], x[2]);
    addMotionPrior(ne, 0, motion, x[0], x[1], x[2]);
    addNonholonomic(ne, 0, sideways01, x[0], x[1]);
    addNonholonomic(ne, 1, sideways12, x[1], x[2]);
    EXPECT_LT((h - h_ceres).norm(), 1e-9 * h_ceres.norm());
    EXPECT_LT((b - b_ceres).norm(), 1e-9 * (1.0 + b_ceres.norm()));
  }
}

INSTANTIATE_TEST_SUITE_P(EveryLoss, NormalEquationsTest,
                         ::testing::Values(RobustLoss::None, RobustLoss::Huber, RobustLoss::Dcs, RobustLoss::GncTls,
                                           RobustLoss::ConvexRelaxation));

TEST(NormalEquations, TheSpreadIsTheSolvesWeightsTimesTheReportedNoise) {
  // M = Σ w² J̃ᵀ (L Σ_r Lᵀ) J̃ with Σ_r = f Σ_s: f J̃ᵀJ̃ per landmark without a loss, and
  // with the ends' Cauchy loss w = ρ'(‖r̃‖²) = 1 / (1 + ‖r̃‖² / a²), J̃ and r̃ from Ceres'
  // own evaluation of the residual blocks (not from addLandmarks' arithmetic).
  Xoshiro256ss rng(5);
  const Eigen::Vector3d x(10.0, 5.0, 0.1);
  const std::vector<GraphLandmark> lms = frameLandmarks(rng, x);
  const double f = 0.3, a = 1.5;
  for (const bool with_loss : {false, true}) {
    WindowGraphConfig c;
    c.end_cauchy_scale_sigma = with_loss ? a : 0.0;  // robust_loss None: the lines have none
    Eigen::MatrixXd h, m, lines, h_alone;
    std::vector<MapShift> shifts;
    {
      NormalEquations ne_h(1, h, nullptr), ne_m(1, m, nullptr), ne_lines(1, lines, nullptr);
      const LandmarkSpread spread{ne_m, ne_lines, std::sqrt(f), shifts};
      addLandmarks(ne_h, 0, lms, c, x, &spread);
      NormalEquations ne(1, h_alone, nullptr);
      addLandmarks(ne, 0, lms, c, x);
    }
    h += lines;  // as WindowGraph::updateCovariance adds them
    m += f * lines;
    EXPECT_LT((h - h_alone).norm(), 1e-12 * h_alone.norm());  // its H is the solve's
    EXPECT_TRUE(shifts.empty());  // no landmark has a map offset
    Eigen::Matrix3d expected = Eigen::Matrix3d::Zero();
    for (const GraphLandmark& lm : lms) {
      const Eigen::Vector2d n = lm.normal.normalized();
      std::unique_ptr<ceres::CostFunction> cost(
          lm.point_to_point ? static_cast<ceres::CostFunction*>(new PointToPointResidual(lm.detection, lm.landmark, lm.covariance))
                            : new PointToLineResidual(lm.detection, lm.landmark, lm.normal, std::sqrt(n.dot(lm.covariance * n))));
      const int rows = cost->num_residuals();
      std::vector<double> r(static_cast<std::size_t>(rows)), jbuf(static_cast<std::size_t>(3 * rows));
      const double* params[] = {x.data()};
      double* jacobians[] = {jbuf.data()};
      ASSERT_TRUE(cost->Evaluate(params, r.data(), jacobians));
      const Eigen::Matrix<double, Eigen::Dynamic, 3> jt =
          Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(jbuf.data(), rows, 3);
      double s2 = 0.0;
      for (const double v : r) s2 += v * v;
      const double w = (with_loss && lm.point_to_point) ? 1.0 / (1.0 + s2 / (a * a)) : 1.0;
      expected += w * w * f * jt.transpose() * jt;
    }
    EXPECT_LT((m - expected).norm(), 1e-9 * expected.norm()) << "loss " << with_loss;
  }
}

TEST(MapShift, IsTheSolvesGradientResponseToMovingTheMapFeature) {
  // Moving the map feature by δ changes the solve's gradient J̃ᵀ w r̃ by response · δ:
  // checked by moving the landmark and differencing the gradient (b of addLandmarks), no loss.
  // Landmarks on one map marking share a key; ends at different map positions do not.
  Xoshiro256ss rng(9);
  const Eigen::Vector3d x(3.0, -2.0, 0.4);
  WindowGraphConfig c;
  c.end_cauchy_scale_sigma = 0.0;
  std::vector<GraphLandmark> lms = frameLandmarks(rng, x);
  for (std::size_t i = 0; i < lms.size(); ++i) {
    lms[i].map_offset_sigma_m = 0.1;
    lms[i].map_marking = static_cast<std::uint32_t>(i % 2);  // lines 0, 2, 4 on marking 0
  }
  std::vector<MapShift> shifts;
  {
    Eigen::MatrixXd h, m, lines;
    NormalEquations ne_h(1, h, nullptr), ne_m(1, m, nullptr), ne_lines(1, lines, nullptr);
    const LandmarkSpread spread{ne_m, ne_lines, 1.0, shifts};
    addLandmarks(ne_h, 0, lms, c, x, &spread);
  }
  ASSERT_EQ(shifts.size(), lms.size());
  EXPECT_EQ(shifts[0].key, shifts[2].key);
  EXPECT_NE(shifts[0].key, shifts[1].key);
  EXPECT_NE(shifts[6].key, shifts[7].key);  // the two ends
  EXPECT_NE(shifts[6].key, shifts[0].key);
  for (std::size_t i = 0; i < lms.size(); ++i) {
    const GraphLandmark& lm = lms[i];
    EXPECT_EQ(shifts[i].sigma_m, 0.1);
    const double step = 1e-6;
    for (int axis = 0; axis < 2; ++axis) {
      if (!lm.point_to_point && axis == 1) {  // a line: only the offset along its normal
        EXPECT_TRUE(shifts[i].response.col(1).isZero());
        continue;
      }
      const Eigen::Vector2d delta = lm.point_to_point ? Eigen::Vector2d(Eigen::Vector2d::Unit(axis)) : lm.normal.normalized();
      GraphLandmark moved = lm;
      moved.landmark += step * delta;
      Eigen::MatrixXd h0, h1;
      Eigen::VectorXd b0, b1;
      {
        NormalEquations ne(1, h0, &b0);
        addLandmarks(ne, 0, {lm}, c, x);
      }
      {
        NormalEquations ne(1, h1, &b1);
        addLandmarks(ne, 0, {moved}, c, x);
      }
      const Eigen::Vector3d numeric = (b1 - b0) / step;
      EXPECT_LT((numeric - shifts[i].response.col(axis)).norm(), 1e-4 * (1.0 + numeric.norm()))
          << (lm.point_to_point ? "end" : "line") << " axis " << axis;
    }
  }
}

TEST(NormalEquations, ALineSetIsItsLandmarksInOneBlock) {
  // The frame's point-to-line landmarks as addLineSet's 5-row block give the H, b and cost
  // of one row each (addLandmarks), away from the set's reference point too; with the set
  // added, addLandmarks adds only the rest (here: the two ends).
  Xoshiro256ss rng(13);
  const Eigen::Vector3d x0(20.0, -4.0, 0.7);
  std::vector<GraphLandmark> lms = frameLandmarks(rng, x0);
  WindowGraphConfig c;  // robust_loss None: the lines are the set's
  LineSet set(x0.head<2>() + Eigen::Vector2d(0.3, -0.2));
  std::vector<GraphLandmark> lines, ends;
  for (const GraphLandmark& lm : lms) {
    ASSERT_EQ(inLineSet(lm, c), !lm.point_to_point);
    if (lm.point_to_point) {
      ends.push_back(lm);
      continue;
    }
    lines.push_back(lm);
    const Eigen::Vector2d n = lm.normal.normalized();
    set.add(lm.detection, lm.landmark, n, lineSigma(n, lm.covariance));
  }
  const Eigen::Matrix<double, 5, 5> s5 = set.factor();
  for (const Eigen::Vector3d& x : {x0, Eigen::Vector3d(x0 + Eigen::Vector3d(0.8, -0.5, 0.05))}) {
    Eigen::MatrixXd h_rows, h_set, h_all, h_split;
    Eigen::VectorXd b_rows, b_set, b_all, b_split;
    double cost_rows = 0.0, cost_set = 0.0;
    {
      NormalEquations ne(1, h_rows, &b_rows, &cost_rows);
      addLandmarks(ne, 0, lines, c, x);
    }
    {
      NormalEquations ne(1, h_set, &b_set, &cost_set);
      addLineSet(ne, 0, s5, set.origin(), x);
    }
    EXPECT_LT((h_set - h_rows).norm(), 1e-9 * h_rows.norm());
    EXPECT_LT((b_set - b_rows).norm(), 1e-9 * (1.0 + b_rows.norm()));
    EXPECT_NEAR(cost_set, cost_rows, 1e-9 * (1.0 + cost_rows));
    {
      NormalEquations ne(1, h_all, &b_all);
      addLandmarks(ne, 0, lms, c, x);
    }
    {
      NormalEquations ne(1, h_split, &b_split);
      addLineSet(ne, 0, s5, set.origin(), x);
      addLandmarks(ne, 0, lms, c, x, nullptr, true);
    }
    EXPECT_LT((h_split - h_all).norm(), 1e-9 * h_all.norm());
    EXPECT_LT((b_split - b_all).norm(), 1e-9 * (1.0 + b_all.norm()));
  }
}

}  // namespace
}  // namespace lanegeo::core::detail
