#include "lanegeo/core/repeated_observations.hpp"

#include <gtest/gtest.h>

namespace lanegeo::core {
namespace {

TEST(RepeatedObservations, CountsTheFramesOfARunPerFeature) {
  RepeatedObservations r(1.0);  // a run ends after 1 s unseen
  const Eigen::Vector2d a(10.25, -3.5), b(10.25, -3.0);
  for (int k = 0; k < 5; ++k) {  // 10 Hz: a seen in 5 frames, b from the third on
    const double t = 0.1 * k;
    r.beginFrame(t);
    EXPECT_EQ(r.observe(a, t), static_cast<std::size_t>(k + 1));
    if (k >= 2) {
      EXPECT_EQ(r.observe(b, t), static_cast<std::size_t>(k - 1));
    }
  }
  EXPECT_EQ(r.features(), 2U);
  // 0.9 s unseen: the run goes on; 1.5 s more: a new run, and the old one was forgotten.
  r.beginFrame(1.3);
  EXPECT_EQ(r.observe(a, 1.3), 6U);
  r.beginFrame(2.9);
  EXPECT_EQ(r.features(), 0U);  // both unseen for more than 1 s
  EXPECT_EQ(r.observe(a, 2.9), 1U);
  r.clear();
  EXPECT_EQ(r.features(), 0U);
}

TEST(RepeatedObservations, AFeatureSeenAfterAGapLongerThanTheMemoryStartsAgain) {
  RepeatedObservations r(0.5);
  const Eigen::Vector2d a(1.0, 2.0);
  EXPECT_EQ(r.observe(a, 0.0), 1U);
  EXPECT_EQ(r.observe(a, 0.4), 2U);
  EXPECT_EQ(r.observe(a, 1.0), 1U);  // 0.6 s later, without beginFrame: still a new run
}

}  // namespace
}  // namespace lanegeo::core
