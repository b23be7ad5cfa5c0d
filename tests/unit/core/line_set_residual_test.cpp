// LineSetResidual: one frame's point-to-line landmarks as one 5-row block must give the
// cost, gradient Jᵀr and Gauss-Newton Hessian JᵀJ of one PointToLineResidual per landmark
// (summed independently here), at poses away from where it was built. EndSetResidual: the
// same for marking ends with their Cauchy loss, against Ceres' evaluation of one block each.
#include "lanegeo/core/line_set_residual.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "lanegeo/core/random.hpp"
#include "lanegeo/core/residuals.hpp"
#include "lanegeo/core/window_graph.hpp"

namespace lanegeo::core {
namespace {

struct Line {
  Eigen::Vector2d d, l, n;
  double sigma;
};

TEST(LineSetResidual, SameCostGradientAndHessianAsOneBlockPerLandmark) {
  // Lane lines left and right, a curve's point with a tilted normal; σ differ.
  const std::vector<Line> lines = {
      {{5.0, 1.8}, {1005.0, 2001.9}, Eigen::Vector2d(0.0, 1.0), 0.10},
      {{12.0, -1.7}, {1012.2, 1998.1}, Eigen::Vector2d(0.0, -1.0), 0.15},
      {{25.0, 3.0}, {1024.8, 2003.4}, Eigen::Vector2d(0.2, 0.98).normalized(), 0.30},
      {{-4.0, -1.6}, {996.1, 1998.2}, Eigen::Vector2d(0.0, 1.0), 0.12}};
  LineSet set(Eigen::Vector2d(1000.0, 2000.0));
  for (const Line& k : lines) set.add(k.d, k.l, k.n, k.sigma);
  ASSERT_EQ(set.size(), 4U);
  const std::unique_ptr<ceres::CostFunction> block(set.create());
  for (const Eigen::Vector3d& x : {Eigen::Vector3d(1000.0, 2000.0, 0.0), Eigen::Vector3d(1000.4, 1999.7, 0.05),
                                  Eigen::Vector3d(1003.0, 2002.0, -0.2)}) {
    const double* params[1] = {x.data()};
    double r[5];
    double j[15];
    double* jacobians[1] = {j};
    ASSERT_TRUE(block->Evaluate(params, r, jacobians));
    const Eigen::Map<const Eigen::Matrix<double, 5, 1>> rv(r);
    const Eigen::Map<const Eigen::Matrix<double, 5, 3, Eigen::RowMajor>> jm(j);
    double cost = 0.0;
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    for (const Line& k : lines) {
      const PointToLineResidual one(k.d, k.l, k.n, k.sigma);
      double ri = 0.0;
      double ji[3];
      double* jac[1] = {ji};
      ASSERT_TRUE(one.Evaluate(params, &ri, jac));
      const Eigen::Map<const Eigen::Vector3d> jv(ji);
      cost += ri * ri;
      g += jv * ri;
      h += jv * jv.transpose();
    }
    EXPECT_NEAR(rv.squaredNorm(), cost, 1e-9 * (1.0 + cost));
    EXPECT_LT((jm.transpose() * rv - g).norm(), 1e-8 * (1.0 + g.norm()));
    EXPECT_LT((jm.transpose() * jm - h).norm(), 1e-8 * (1.0 + h.norm()));
  }
}

/// Ceres' own evaluation (cost, gradient, Gauss-Newton Hessian of the loss-corrected
/// Jacobian) of `blocks` on the pose x, with their losses applied.
struct Evaluated {
  double cost = 0.0;
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
};
Evaluated evaluateWithCeres(ceres::Problem& problem) {
  Evaluated e;
  std::vector<double> gradient;
  ceres::CRSMatrix j;
  problem.Evaluate(ceres::Problem::EvaluateOptions(), &e.cost, nullptr, &gradient, &j);
  for (int row = 0; row < j.num_rows; ++row) {
    Eigen::Vector3d jr = Eigen::Vector3d::Zero();
    for (int k = j.rows[static_cast<std::size_t>(row)]; k < j.rows[static_cast<std::size_t>(row) + 1]; ++k)
      jr(j.cols[static_cast<std::size_t>(k)]) = j.values[static_cast<std::size_t>(k)];
    e.h += jr * jr.transpose();
  }
  e.g = Eigen::Map<const Eigen::Vector3d>(gradient.data());
  return e;
}

TEST(EndSetResidual, SameCostGradientAndHessianAsOneCauchyBlockPerEnd) {
  // Three ends near the pose, one 4 m off (deep in the Cauchy tail), anisotropic Σ.
  struct End {
    Eigen::Vector2d d, l;
    Eigen::Matrix2d cov;
  };
  Eigen::Matrix2d tilted;
  tilted << 0.04, 0.01, 0.01, 0.02;
  const std::vector<End> ends = {{{8.0, 1.75}, {1008.1, 2001.7}, 0.01 * Eigen::Matrix2d::Identity()},
                                 {{14.0, -1.75}, {1013.9, 1998.3}, tilted},
                                 {{20.0, 1.75}, {1020.0, 2001.8}, 0.02 * Eigen::Matrix2d::Identity()},
                                 {{26.0, -1.75}, {1030.0, 1998.2}, 0.01 * Eigen::Matrix2d::Identity()}};
  for (const Eigen::Vector3d& x0 : {Eigen::Vector3d(1000.0, 2000.0, 0.0), Eigen::Vector3d(1000.3, 1999.8, 0.03),
                                   Eigen::Vector3d(998.0, 2001.0, -0.1)}) {
    Eigen::Vector3d xa = x0, xb = x0;
    ceres::Problem::Options keep_loss;
    keep_loss.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::CauchyLoss cauchy(3.0);
    ceres::Problem one_per_end(keep_loss), set_problem;
    auto* set = new EndSetResidual(3.0);
    for (const End& k : ends) {
      one_per_end.AddResidualBlock(new PointToPointResidual(k.d, k.l, k.cov), &cauchy, xa.data());
      set->add(k.d, k.l, k.cov);
    }
    set_problem.AddResidualBlock(set, nullptr, xb.data());
    const Evaluated a = evaluateWithCeres(one_per_end), b = evaluateWithCeres(set_problem);
    EXPECT_NEAR(b.cost, a.cost, 1e-9 * (1.0 + a.cost));
    EXPECT_LT((b.g - a.g).norm(), 1e-8 * (1.0 + a.g.norm()));
    EXPECT_LT((b.h - a.h).norm(), 1e-8 * (1.0 + a.h.norm()));
    // The loss matters here: without it the cost would be larger (the far end).
    ceres::Problem plain;
    for (const End& k : ends) plain.AddResidualBlock(new PointToPointResidual(k.d, k.l, k.cov), nullptr, xa.data());
    EXPECT_GT(evaluateWithCeres(plain).cost, 1.5 * a.cost);
  }
}

TEST(EndSetResidual, OneEndGivesARankDeficientButExactFactor) {
  // One end constrains x, y and (through the lever arm) θ only in two directions: H has
  // rank 2, the factor must still reproduce cost, gradient and H.
  Eigen::Vector3d xa(0.2, -0.1, 0.01), xb = xa;
  ceres::Problem a, b;
  const Eigen::Matrix2d cov = 0.01 * Eigen::Matrix2d::Identity();
  a.AddResidualBlock(new PointToPointResidual({10.0, 0.0}, {10.0, 0.0}, cov), nullptr, xa.data());
  auto* set = new EndSetResidual(0.0);  // no loss
  set->add({10.0, 0.0}, {10.0, 0.0}, cov);
  b.AddResidualBlock(set, nullptr, xb.data());
  const Evaluated ea = evaluateWithCeres(a), eb = evaluateWithCeres(b);
  EXPECT_NEAR(eb.cost, ea.cost, 1e-12 * (1.0 + ea.cost));
  EXPECT_LT((eb.g - ea.g).norm(), 1e-9 * (1.0 + ea.g.norm()));
  EXPECT_LT((eb.h - ea.h).norm(), 1e-9 * (1.0 + ea.h.norm()));
}

/// Noisy point-to-line landmarks on lines y = ±1.75 and a marking end, 15 frames through a
/// 10-frame window (marginalisation included): the same poses and covariance either way.
TEST(LineSetResidual, WindowGraphSolvesTheSameWithAndWithoutIt) {
  WindowGraphConfig on;
  WindowGraphConfig off;
  off.compress_line_landmarks = false;
  WindowGraph a(on), b(off);
  Xoshiro256ss rng(5);
  for (int k = 0; k < 15; ++k) {
    const Pose2 truth{1.2 * k, 0.0, 0.0};
    const Pose2 odometry{1.2 * k + 0.8, -0.3, 0.01};
    std::vector<GraphLandmark> lms;
    for (int i = 0; i < 12; ++i) {
      GraphLandmark lm;
      const double side = i % 2 == 0 ? 1.75 : -1.75;
      lm.detection = Eigen::Vector2d(uniformReal(rng, 2.0, 30.0), side + uniformReal(rng, -0.05, 0.05));
      lm.landmark = Eigen::Vector2d(truth.x + lm.detection.x() + 0.3, side);
      lm.normal = Eigen::Vector2d::UnitY();
      lm.covariance = Eigen::Matrix2d::Identity() * uniformReal(rng, 0.004, 0.02);
      lms.push_back(lm);
    }
    for (const double ahead : {10.0, 16.0}) {  // dash ends: point-to-point, Cauchy
      GraphLandmark end;
      end.detection = Eigen::Vector2d(ahead, 1.75);
      end.landmark = truth.transform(end.detection);
      if (k % 4 == 3 && ahead > 12.0) end.landmark.x() += 2.5;  // now and then a wrong one
      end.point_to_point = true;
      end.map_offset_sigma_m = 0.1;
      lms.push_back(end);
    }
    a.addFrame(0.1 * k, odometry, odometry, lms);
    b.addFrame(0.1 * k, odometry, odometry, lms);
    ASSERT_TRUE(a.solve().usable);
    ASSERT_TRUE(b.solve().usable);
    EXPECT_LT((toVector(a.newestPose()) - toVector(b.newestPose())).norm(), 1e-9) << "frame " << k;
    EXPECT_LT((a.newestCovariance() - b.newestCovariance()).norm(), 1e-9 * b.newestCovariance().norm());
    EXPECT_LT(std::abs(a.newestPose().y), 0.05);  // and the lines did hold it
  }
}

}  // namespace
}  // namespace lanegeo::core
