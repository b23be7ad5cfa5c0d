#include "lanegeo/core/se2.hpp"

#include <gtest/gtest.h>

namespace lanegeo::core {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(NormalizeAngle, WrapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(normalizeAngle(0.5), 0.5);
  EXPECT_NEAR(normalizeAngle(3.0 * kPi), kPi, 1e-12);
  EXPECT_NEAR(normalizeAngle(-kPi), kPi, 1e-12);  // -pi maps to +pi
  EXPECT_NEAR(normalizeAngle(2.0 * kPi + 0.1), 0.1, 1e-12);
  EXPECT_NEAR(normalizeAngle(-2.5 * kPi), -0.5 * kPi, 1e-12);
}

TEST(Pose2, ComposeByHand) {
  // (1, 2, 90°) ⊕ (3, 0, 90°): the local x axis points along world y.
  const Pose2 a{1.0, 2.0, kPi / 2};
  const Pose2 c = a.compose({3.0, 0.0, kPi / 2});
  EXPECT_NEAR(c.x, 1.0, 1e-12);
  EXPECT_NEAR(c.y, 5.0, 1e-12);
  EXPECT_NEAR(c.yaw, kPi, 1e-12);
}

TEST(Pose2, InverseAndBetween) {
  const Pose2 a{1.0, -2.0, 0.7}, b{-3.0, 4.0, -2.9};
  const Pose2 id = a.compose(a.inverse());
  EXPECT_NEAR(id.x, 0.0, 1e-12);
  EXPECT_NEAR(id.y, 0.0, 1e-12);
  EXPECT_NEAR(id.yaw, 0.0, 1e-12);
  const Pose2 back = a.compose(a.between(b));
  EXPECT_NEAR(back.x, b.x, 1e-12);
  EXPECT_NEAR(back.y, b.y, 1e-12);
  EXPECT_NEAR(back.yaw, b.yaw, 1e-12);
  // between of (0,0,0) and (2,0,0) seen from a pose rotated by 90°: (0, -2).
  const Pose2 r{0.0, 0.0, kPi / 2};
  const Pose2 rel = r.between({2.0, 0.0, kPi / 2});
  EXPECT_NEAR(rel.x, 0.0, 1e-12);
  EXPECT_NEAR(rel.y, -2.0, 1e-12);
}

TEST(Se2ExpLog, PureTranslationAndQuarterTurn) {
  const Pose2 t = expSE2({2.0, -1.0, 0.0});
  EXPECT_NEAR(t.x, 2.0, 1e-12);
  EXPECT_NEAR(t.y, -1.0, 1e-12);
  // exp(rho = (π/2, 0), θ = π/2): the arc of radius 1 ends at (1, 1).
  const Pose2 q = expSE2({kPi / 2, 0.0, kPi / 2});
  EXPECT_NEAR(q.x, 1.0, 1e-12);
  EXPECT_NEAR(q.y, 1.0, 1e-12);
  EXPECT_NEAR(q.yaw, kPi / 2, 1e-12);
}

TEST(Se2ExpLog, RoundTrip) {
  for (const Eigen::Vector3d& xi : {Eigen::Vector3d(0.3, -0.2, 1e-12), Eigen::Vector3d(5.0, 2.0, -2.0),
                                   Eigen::Vector3d(-1.0, 4.0, 3.0)}) {
    const Eigen::Vector3d back = logSE2(expSE2(xi));
    EXPECT_NEAR((back - xi).norm(), 0.0, 1e-9) << xi.transpose();
  }
}

TEST(Pose2, FiniteCheck) {
  EXPECT_TRUE((Pose2{1.0, 2.0, 3.0}.isFinite()));
  EXPECT_FALSE((Pose2{NAN, 2.0, 3.0}.isFinite()));
  EXPECT_FALSE((Pose2{1.0, INFINITY, 3.0}.isFinite()));
}

}  // namespace
}  // namespace lanegeo::core
