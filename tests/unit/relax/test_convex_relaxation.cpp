// The window relaxation on small windows with planted outliers, where it is tight: the
// true poses and the true inlier set are known by construction.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "lanegeo/core/window_graph.hpp"
#include "lanegeo/relax/convex_relaxation.hpp"

namespace lanegeo::relax {
namespace {

using core::GraphLandmark;
using core::Pose2;

// Three frames 1.5 m apart on a gentle curve; the odometry has the truth's relative motion
// but a global bias of (1.2, -0.8) m and 0.01 rad. The two outliers of each frame agree with
// each other (a pose 2.6 m off, as an aliased lane would): 6 associations against 18.
struct Scene {
  std::vector<Pose2> truth;
  std::vector<Pose2> odometry;
  std::vector<std::vector<GraphLandmark>> landmarks;
  std::vector<std::vector<bool>> inlier;
};

Scene scene() {
  Scene s;
  const Pose2 bias{1.2, -0.8, 0.01};
  // Detection points in the vehicle frame: two lane lines and a stop line ahead.
  const std::vector<Eigen::Vector2d> points = {{2.0, 1.8}, {6.0, 1.8}, {10.0, 1.8}, {3.0, -1.7},
                                               {8.0, -1.7}, {12.0, 0.5}};
  const std::vector<Eigen::Vector2d> normals = {{0, 1}, {0, 1}, {0, 1}, {0, 1}, {0, 1}, {1, 0}};
  for (int j = 0; j < 3; ++j) {
    const Pose2 t{100.0 + 1.5 * j, 50.0 + 0.05 * j * j, 0.3 + 0.02 * j};
    s.truth.push_back(t);
    s.odometry.push_back(bias.compose(t));
    std::vector<GraphLandmark> lms;
    std::vector<bool> in;
    for (std::size_t i = 0; i < points.size() + 2; ++i) {
      GraphLandmark lm;
      const bool outlier = i >= points.size();
      lm.detection = outlier ? Eigen::Vector2d(4.0 + 3.0 * static_cast<double>(i - points.size()), 0.0)
                             : points[i];
      // Small deterministic map error on the inliers (±1 cm), 2.6 m off for the outliers.
      const Eigen::Vector2d err = outlier ? Eigen::Vector2d(2.0, -1.7)
                                          : Eigen::Vector2d(0.01 * std::sin(3.0 * (static_cast<double>(i) + static_cast<double>(j))),
                                                            0.01 * std::cos(5.0 * static_cast<double>(i)));
      lm.landmark = t.rotation() * lm.detection + t.translation() + err;
      lm.normal = t.rotation() * (outlier ? Eigen::Vector2d(0, 1) : normals[i]);
      lm.covariance = Eigen::Matrix2d::Identity() * 0.05 * 0.05;
      // Map markings: the left line 1, the right line 2, the stop line 3; the outliers
      // match markings 9 and 10.
      lm.map_marking = outlier ? static_cast<std::uint32_t>(9 + i - points.size()) : (i < 3 ? 1u : i < 5 ? 2u : 3u);
      lms.push_back(lm);
      in.push_back(!outlier);
    }
    s.landmarks.push_back(lms);
    s.inlier.push_back(in);
  }
  return s;
}

core::WindowView view(const Scene& s, const core::WindowGraphConfig& config) {
  core::WindowView v;
  v.config = &config;
  v.prior_mean = Eigen::Vector3d(s.odometry[0].x, s.odometry[0].y, s.odometry[0].yaw);
  v.prior_information = Eigen::Vector3d(1.0 / 9.0, 1.0 / 9.0, 1.0 / (0.02 * 0.02)).asDiagonal();
  for (std::size_t j = 0; j < s.truth.size(); ++j)
    v.frames.push_back({0.1 * static_cast<double>(j), s.odometry[j],
                        Eigen::Vector3d(s.odometry[j].x, s.odometry[j].y, s.odometry[j].yaw),
                        &s.landmarks[j]});
  return v;
}

// Four binary variables (the default is 3): the outliers' marking 9 is among them.
ConvexRelaxationConfig fourCorrespondences() {
  ConvexRelaxationConfig c;
  c.max_correspondences = 4;
  return c;
}

void expectTruth(const core::InlierSelection& sel, const Scene& s, double tol_m) {
  ASSERT_TRUE(sel.usable) << "solver code " << sel.solver_code;
  ASSERT_EQ(sel.poses.size(), s.truth.size());
  for (std::size_t j = 0; j < s.truth.size(); ++j) {
    EXPECT_NEAR(sel.poses[j].x(), s.truth[j].x, tol_m) << "frame " << j;
    EXPECT_NEAR(sel.poses[j].y(), s.truth[j].y, tol_m) << "frame " << j;
    EXPECT_NEAR(sel.poses[j].z(), s.truth[j].yaw, 2e-3) << "frame " << j;
    for (std::size_t l = 0; l < s.inlier[j].size(); ++l)
      EXPECT_EQ(sel.weights[j][l], s.inlier[j][l] ? 1.0 : 0.0) << "frame " << j << " landmark " << l;
  }
}

TEST(ConvexRelaxation, PointToPointWindowIsTightAndFindsThePlantedOutliers) {
  const Scene s = scene();
  core::WindowGraphConfig g;
  g.point_to_line = false;
  const core::InlierSelection sel = relaxWindow(view(s, g), fourCorrespondences());
  // Five correspondences (markings 1, 2, 3, 9, 10 with 9, 6, 3, 3, 3 associations): the
  // four largest get a binary variable (ties: the lower marking), marking 10 is decided
  // at the rounded pose.
  EXPECT_EQ(sel.relaxed_correspondences, 4u);
  expectTruth(sel, s, 0.02);
  // Rank one up to the interior-point tolerance: the relaxation is exact.
  EXPECT_LT(sel.second_eigenvalue_ratio, 1e-2);
}

TEST(ConvexRelaxation, PointToLineWindowIsTightAndFindsThePlantedOutliers) {
  const Scene s = scene();
  core::WindowGraphConfig g;  // point_to_line
  const core::InlierSelection sel = relaxWindow(view(s, g), fourCorrespondences());
  expectTruth(sel, s, 0.03);
  EXPECT_LT(sel.second_eigenvalue_ratio, 1e-2);
}

// Two equally good answers: the outliers are as many as the inliers and the prior sits
// half-way. The binary problem has two optima of equal cost; the relaxation's optimum is
// their mixture, and λ₂/λ₁ says so (the diagnostic that tells a loose relaxation).
TEST(ConvexRelaxation, EqualAlternativesGiveAMixtureAndSayIt) {
  Scene s = scene();
  core::WindowGraphConfig g;
  g.point_to_line = false;
  for (std::size_t j = 0; j < s.truth.size(); ++j) {
    std::vector<GraphLandmark> lms;
    for (std::size_t l = 0; l < 2; ++l) {
      GraphLandmark in = s.landmarks[j][l];
      in.landmark = s.truth[j].rotation() * in.detection + s.truth[j].translation();
      GraphLandmark out = in;
      out.landmark += Eigen::Vector2d(0.0, 2.0);
      out.map_marking = 9;
      lms.push_back(in);
      lms.push_back(out);
    }
    s.landmarks[j] = lms;
  }
  core::WindowView v = view(s, g);
  v.prior_mean = Eigen::Vector3d(s.truth[0].x, s.truth[0].y + 1.0, s.truth[0].yaw);
  for (auto& f : v.frames) {
    const auto k = static_cast<std::size_t>(&f - &v.frames[0]);
    const Pose2 mid{s.truth[k].x, s.truth[k].y + 1.0, s.truth[k].yaw};
    f.odometry = mid;
    f.estimate = Eigen::Vector3d(mid.x, mid.y, mid.yaw);
  }
  const core::InlierSelection sel = relaxWindow(v, {});
  EXPECT_EQ(sel.relaxed_correspondences, 2u);
  EXPECT_GT(sel.second_eigenvalue_ratio, 0.1);
}

TEST(ConvexRelaxation, CappedCorrespondencesStillDecideEveryAssociation) {
  const Scene s = scene();
  core::WindowGraphConfig g;
  g.point_to_line = false;
  ConvexRelaxationConfig c;
  c.max_correspondences = 2;
  const core::InlierSelection sel = relaxWindow(view(s, g), c);
  EXPECT_EQ(sel.relaxed_correspondences, 2u);
  expectTruth(sel, s, 0.02);  // markings 3, 9 and 10 are decided at the rounded poses
}

TEST(ConvexRelaxation, WindowGraphSolvesFromTheSelection) {
  const Scene s = scene();
  core::WindowGraphConfig g;
  g.point_to_line = false;
  g.robust_loss = core::RobustLoss::ConvexRelaxation;
  // The scene's poses are not a car's path (heading 0.3 rad while moving along x): no
  // motion or non-holonomic prior.
  g.motion_prior_sigma_accel_mps2 = 0.0;
  g.nonholonomic_sigma_mps = 0.0;
  core::WindowGraph graph(g);
  for (std::size_t j = 0; j < s.truth.size(); ++j)
    graph.addFrame(0.1 * static_cast<double>(j), s.odometry[j], s.odometry[j], s.landmarks[j]);
  EXPECT_THROW(graph.solve(), std::logic_error);  // no selector
  graph.setInlierSelector(makeConvexRelaxationSelector());
  const core::GraphSolveSummary sum = graph.solve();
  ASSERT_TRUE(sum.usable);
  EXPECT_TRUE(sum.relaxation_usable);
  for (std::size_t j = 0; j < s.truth.size(); ++j) {
    EXPECT_NEAR(graph.pose(j).x, s.truth[j].x, 0.02);
    EXPECT_NEAR(graph.pose(j).y, s.truth[j].y, 0.02);
    for (std::size_t l = 0; l < s.inlier[j].size(); ++l)
      EXPECT_EQ(graph.landmarksOf(j)[l].gnc_weight, s.inlier[j][l] ? 1.0 : 0.0);
  }
}

TEST(ConvexRelaxation, RejectsABadConfig) {
  const Scene s = scene();
  core::WindowGraphConfig g;
  ConvexRelaxationConfig c;
  c.max_correspondences = 0;
  EXPECT_THROW(relaxWindow(view(s, g), c), std::invalid_argument);
  c.max_correspondences = kMaxCorrespondences + 1;
  EXPECT_THROW(relaxWindow(view(s, g), c), std::invalid_argument);
  c.max_correspondences = 4;
  c.noise_bound_sigma = -1.0;
  EXPECT_THROW(relaxWindow(view(s, g), c), std::invalid_argument);
  core::WindowView v = view(s, g);
  v.config = nullptr;
  EXPECT_THROW(relaxWindow(v, {}), std::invalid_argument);
}

}  // namespace
}  // namespace lanegeo::relax
