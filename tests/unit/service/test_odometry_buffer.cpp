// OdometryBuffer: ordering, caps and the prior at a stamp (hand-computed interpolation).
#include <gtest/gtest.h>

#include <cmath>

#include "lanegeo/service/odometry_buffer.hpp"

namespace {

using namespace lanegeo;
using service::OdometryBuffer;
using service::OdometryPush;
using service::PriorStatus;

service::OdometryConfig config() {
  service::OdometryConfig c;
  c.buffer_size = 4;
  c.max_gap_s = 1.0;
  c.max_extrapolation_s = 0.05;
  return c;
}

TEST(OdometryBuffer, InterpolatesBetweenTheBracketingPoses) {
  OdometryBuffer b(config());
  ASSERT_EQ(b.push({10.0, {0.0, 0.0, 0.0}}), OdometryPush::Accepted);
  ASSERT_EQ(b.push({10.5, {2.0, 1.0, 0.2}}), OdometryPush::Accepted);
  const auto p = b.priorAt(10.125);  // a quarter of the way
  ASSERT_EQ(p.status, PriorStatus::Ok);
  EXPECT_DOUBLE_EQ(p.pose.x, 0.5);
  EXPECT_DOUBLE_EQ(p.pose.y, 0.25);
  EXPECT_NEAR(p.pose.yaw, 0.05, 1e-12);
  EXPECT_EQ(b.priorAt(10.5).pose.x, 2.0);  // exact stamp
}

TEST(OdometryBuffer, YawInterpolatesAlongTheShorterArc) {
  OdometryBuffer b(config());
  b.push({0.0, {0.0, 0.0, 3.0}});
  b.push({1.0, {0.0, 0.0, -3.0}});  // 0.283 rad apart across ±pi
  const auto p = b.priorAt(0.5);
  EXPECT_NEAR(std::abs(p.pose.yaw), M_PI, 1e-9);
}

TEST(OdometryBuffer, RejectsNonFiniteAndOutOfOrderSamples) {
  OdometryBuffer b(config());
  EXPECT_EQ(b.push({1.0, {NAN, 0.0, 0.0}}), OdometryPush::NonFinite);
  EXPECT_EQ(b.push({INFINITY, {0.0, 0.0, 0.0}}), OdometryPush::NonFinite);
  EXPECT_EQ(b.push({1.0, {0.0, 0.0, 0.0}}), OdometryPush::Accepted);
  EXPECT_EQ(b.push({1.0, {1.0, 0.0, 0.0}}), OdometryPush::OutOfOrder);
  EXPECT_EQ(b.push({0.5, {1.0, 0.0, 0.0}}), OdometryPush::OutOfOrder);
  EXPECT_EQ(b.size(), 1U);
}

TEST(OdometryBuffer, ReportsWhyThereIsNoPrior) {
  OdometryBuffer b(config());
  EXPECT_EQ(b.priorAt(1.0).status, PriorStatus::Empty);
  for (double t : {1.0, 1.1, 1.2, 1.3, 1.4, 3.0}) b.push({t, {t, 0.0, 0.0}});
  EXPECT_EQ(b.size(), 4U);                                  // capped: 1.0 and 1.1 dropped
  EXPECT_EQ(b.priorAt(1.05).status, PriorStatus::TooOld);   // older than what is kept
  EXPECT_EQ(b.priorAt(1.17).status, PriorStatus::Ok);       // held within 0.05 s of 1.2
  EXPECT_EQ(b.priorAt(2.0).status, PriorStatus::Gap);       // 1.4 .. 3.0 is 1.6 s
  EXPECT_EQ(b.priorAt(3.04).status, PriorStatus::Ok);       // held within 0.05 s
  EXPECT_EQ(b.priorAt(3.2).status, PriorStatus::NotCovered);
  EXPECT_EQ(b.newestStamp().value(), 3.0);
}

TEST(OdometryBuffer, AFrameFarAheadOfTheOdometryIsNotWorthWaitingFor) {
  OdometryBuffer b(config());  // max_gap_s 1.0
  EXPECT_FALSE(b.worthWaiting(1.0));  // no odometry at all: nothing to wait for
  for (double t : {10.0, 10.1, 10.2}) b.push({t, {t, 0.0, 0.0}});
  EXPECT_EQ(b.priorAt(10.5).status, PriorStatus::NotCovered);
  EXPECT_TRUE(b.worthWaiting(10.5));    // the next samples can cover it
  EXPECT_TRUE(b.worthWaiting(11.2));    // max_gap_s past the newest: still
  EXPECT_FALSE(b.worthWaiting(11.25));  // beyond: no real-time stream covers it in the wait
  EXPECT_FALSE(b.worthWaiting(3610.2));  // a camera clock 1 h ahead of the odometry
}

TEST(OdometryBuffer, ThreeSamplesInARowFarInThePastAreAClockJumpBack) {
  service::OdometryConfig c = config();
  c.clock_jump_s = 10.0;
  c.clock_jump_samples = 3;
  OdometryBuffer b(c);
  for (double t : {3600.0, 3600.1, 3600.2}) EXPECT_EQ(b.push({t, {t, 0.0, 0.0}}), OdometryPush::Accepted);
  // 5 s back: within clock_jump_s, an ordinary out-of-order sample, never a jump.
  for (double t : {3595.0, 3595.1, 3595.2, 3595.3}) EXPECT_EQ(b.push({t, {0.0, 0.0, 0.0}}), OdometryPush::OutOfOrder);
  // A lone sample 1 h back, then an in-order one: the run is broken.
  EXPECT_EQ(b.push({0.0, {9.0, 0.0, 0.0}}), OdometryPush::OutOfOrder);
  EXPECT_EQ(b.push({3600.3, {3600.3, 0.0, 0.0}}), OdometryPush::Accepted);
  // Two far back, then one going backwards among them: the run restarts at that one.
  EXPECT_EQ(b.push({1.0, {1.0, 0.0, 0.0}}), OdometryPush::OutOfOrder);
  EXPECT_EQ(b.push({1.1, {1.1, 0.0, 0.0}}), OdometryPush::OutOfOrder);
  EXPECT_EQ(b.push({0.5, {0.5, 0.0, 0.0}}), OdometryPush::OutOfOrder);
  EXPECT_EQ(b.push({0.6, {0.6, 0.0, 0.0}}), OdometryPush::OutOfOrder);
  EXPECT_EQ(b.push({0.7, {0.7, 0.0, 0.0}}), OdometryPush::ClockJumpBack);  // 0.5, 0.6, 0.7
  EXPECT_EQ(b.size(), 3U);
  EXPECT_EQ(b.newestStamp().value(), 0.7);
  EXPECT_NEAR(b.priorAt(0.55).pose.x, 0.55, 1e-12);  // the new time base interpolates
  EXPECT_EQ(b.priorAt(3600.0).status, PriorStatus::NotCovered);
  EXPECT_EQ(b.push({0.8, {0.8, 0.0, 0.0}}), OdometryPush::Accepted);
}

TEST(OdometryBuffer, ClockJumpDetectionOffRejectsEveryOlderSample) {
  service::OdometryConfig c = config();
  c.clock_jump_s = 0.0;
  OdometryBuffer b(c);
  EXPECT_EQ(b.push({3600.0, {0.0, 0.0, 0.0}}), OdometryPush::Accepted);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(b.push({0.1 * i, {0.0, 0.0, 0.0}}), OdometryPush::OutOfOrder);
  EXPECT_EQ(b.newestStamp().value(), 3600.0);
}

}  // namespace
