// detail::NormalEquations (lib/core/src/window_normal_equations.hpp): H = J̃ᵀJ̃ and b = J̃ᵀr̃
// of the window's factors accumulated directly must equal what Ceres' Problem::Evaluate
// gives for one residual block per factor with the same losses (its Jacobian and residuals
// after its loss correction), for every robust loss the presets use.
#include "window_normal_equations.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <vector>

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
    lm.reported_extra_variance_m2 = lm.point_to_point ? 0.02 : 0.0;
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

  for (const bool reporting : {false, true}) {
    ceres::Problem::Options po;
    po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(po);
    std::vector<LandmarkLoss> losses;
    losses.reserve(3 * lms[0].size());
    problem.AddResidualBlock(PosePriorResidual::create(prior_mean, prior_info), nullptr, x[0].data());
    for (std::size_t k = 0; k < 3; ++k)
      for (const GraphLandmark& lm : lms[k]) {
        const Eigen::Matrix2d cov = lm.covariance + (reporting ? lm.reported_extra_variance_m2 : 0.0) *
                                                        Eigen::Matrix2d::Identity();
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
    for (Eigen::Index k = 0; k < 3; ++k) addLandmarks(ne, k, lms[static_cast<std::size_t>(k)], c, reporting, x[static_cast<std::size_t>(k)]);
    addOdometry(ne, 0, odo01, x[0], x[1]);
    addOdometry(ne, 1, odo12, x[1], x[2]);
    addMotionPrior(ne, 0, motion, x[0], x[1], x[2]);
    addNonholonomic(ne, 0, sideways01, x[0], x[1]);
    addNonholonomic(ne, 1, sideways12, x[1], x[2]);
    EXPECT_LT((h - h_ceres).norm(), 1e-9 * h_ceres.norm()) << "reporting " << reporting;
    EXPECT_LT((b - b_ceres).norm(), 1e-9 * (1.0 + b_ceres.norm())) << "reporting " << reporting;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryLoss, NormalEquationsTest,
                         ::testing::Values(RobustLoss::None, RobustLoss::Huber, RobustLoss::Dcs, RobustLoss::GncTls,
                                           RobustLoss::ConvexRelaxation));

TEST(NormalEquations, ReportingCovarianceOnlyWidensTheEnds) {
  // A sanity check of the reporting switch on its own: with extra variance on the ends, H
  // is smaller (in the positive semi-definite order) than without.
  Xoshiro256ss rng(3);
  const Eigen::Vector3d x(10.0, 5.0, 0.1);
  const std::vector<GraphLandmark> lms = frameLandmarks(rng, x);
  WindowGraphConfig c;
  c.end_cauchy_scale_sigma = 0.0;  // no loss: the weights do not depend on the residuals
  Eigen::MatrixXd h_solve, h_report;
  {
    NormalEquations ne(1, h_solve, nullptr);
    addLandmarks(ne, 0, lms, c, false, x);
  }
  {
    NormalEquations ne(1, h_report, nullptr);
    addLandmarks(ne, 0, lms, c, true, x);
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(h_solve - h_report);
  EXPECT_GT(es.eigenvalues().minCoeff(), -1e-9);
  EXPECT_GT(es.eigenvalues().maxCoeff(), 1.0);  // and they do differ
}

}  // namespace
}  // namespace lanegeo::core::detail
