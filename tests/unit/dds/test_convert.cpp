// msg <-> core conversions at the DDS edge, against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "lanegeo/dds/convert.hpp"
#include "lanegeo/core/quaternion_yaw.hpp"

namespace {

using namespace lanegeo;

TEST(Convert, TimeSplitsIntoFlooredSecondsAndNanoseconds) {
  auto t = dds::toTimeMsg(1700000000.25);
  EXPECT_EQ(t.sec(), 1700000000);
  EXPECT_EQ(t.nanosec(), 250000000U);
  t = dds::toTimeMsg(-1.5);  // floor(-1.5) = -2, remainder +0.5 s
  EXPECT_EQ(t.sec(), -2);
  EXPECT_EQ(t.nanosec(), 500000000U);
  t = dds::toTimeMsg(2.9999999999);  // rounds up into the next second
  EXPECT_EQ(t.sec(), 3);
  EXPECT_EQ(t.nanosec(), 0U);
  EXPECT_DOUBLE_EQ(dds::fromTimeMsg(dds::toTimeMsg(12.125)), 12.125);
  EXPECT_EQ(dds::fromTimeMsg(dds::toTimeMsg(-1.5)), -1.5);
  builtin_interfaces::msg::Time carry;  // nanosec not normalised: 1 s + 1.25e9 ns
  carry.sec(1);
  carry.nanosec(1250000000U);
  EXPECT_EQ(dds::fromTimeMsg(carry), 2.25);
}

TEST(Convert, StampsReadFromNineDecimalTextComeBackAsTheSameDouble) {
  // A replay sends the stamps `lanegeo run` parses from text ("%.9f"); the service must get
  // the same doubles back, to the bit, for small (simulated) and epoch stamps alike.
  for (const double base : {0.0, 1000.0, 1700000000.0}) {
    for (int k = 0; k < 36000; k += 7) {  // one hour at 10 Hz, every 7th frame
      char text[64];
      std::snprintf(text, sizeof text, "%.9f", base + 0.1 * k + 1e-9 * (k % 1000));
      const double s = std::strtod(text, nullptr);
      const double back = dds::fromTimeMsg(dds::toTimeMsg(s));
      ASSERT_EQ(std::memcmp(&back, &s, sizeof s), 0) << text << " came back as " << back;
    }
  }
}

TEST(Convert, TimeRejectsNonFiniteAndOutOfRangeStamps) {
  EXPECT_THROW(dds::toTimeMsg(std::nan("")), std::invalid_argument);
  EXPECT_THROW(dds::toTimeMsg(INFINITY), std::invalid_argument);
  EXPECT_THROW(dds::toTimeMsg(3e9), std::invalid_argument);
}

TEST(Convert, YawQuaternionRoundTripKeepsTheSign) {
  for (double yaw : {0.0, 0.3, -0.3, 1.5, -2.9, 3.1}) {
    const auto q = dds::yawToQuaternion(yaw);
    EXPECT_NEAR(dds::quaternionToYaw(q), yaw, 1e-12) << yaw;
  }
  // The service's conversion is the TUM reader's, bit for bit (a non-unit quaternion too).
  geometry_msgs::msg::Quaternion odd;
  odd.x(0.01);
  odd.y(-0.02);
  odd.z(0.412345678);
  odd.w(0.9);
  EXPECT_EQ(dds::quaternionToYaw(odd), core::yawFromQuaternion(0.01, -0.02, 0.412345678, 0.9));
  const auto q = dds::yawToQuaternion(M_PI / 2);  // (0, 0, sin 45°, cos 45°)
  EXPECT_NEAR(q.z(), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(q.w(), std::sqrt(0.5), 1e-15);
}

TEST(Convert, PoseCovarianceGoesToTheXYYawEntriesOfTheRos6x6) {
  Eigen::Matrix3d cov;
  cov << 1, 2, 3, 4, 5, 6, 7, 8, 9;
  const auto msg = dds::toPoseMsg({10.0, {1.0, 2.0, 0.5}}, cov, "map");
  const auto& c = msg.pose().covariance();
  EXPECT_EQ(c[0], 1);   // (x, x)
  EXPECT_EQ(c[1], 2);   // (x, y)
  EXPECT_EQ(c[5], 3);   // (x, yaw)
  EXPECT_EQ(c[6], 4);   // (y, x)
  EXPECT_EQ(c[30], 7);  // (yaw, x)
  EXPECT_EQ(c[35], 9);  // (yaw, yaw)
  EXPECT_EQ(c[14], 0);  // (z, z): planar estimate
  Eigen::Matrix3d back;
  const auto pose = dds::fromPoseMsg(msg, &back);
  EXPECT_EQ(back, cov);
  EXPECT_DOUBLE_EQ(pose.stamp, 10.0);
  EXPECT_DOUBLE_EQ(pose.pose.x, 1.0);
  EXPECT_NEAR(pose.pose.yaw, 0.5, 1e-12);
  EXPECT_EQ(msg.header().frame_id(), "map");
}

TEST(Convert, DetectionFrameRoundTripKeepsMarkingsAndDropsZ) {
  core::DetectionFrame f;
  f.stamp = 5.5;
  f.frame_id = "base_link";
  core::DetectedMarking m;
  m.type = core::MarkingType::Dashed;
  m.confidence = 0.75F;
  m.points = {{4.1, 1.7}, {9.3, 1.8}};
  f.markings.push_back(m);
  auto msg = dds::toMsg(f);
  ASSERT_EQ(msg.markings().size(), 1U);
  EXPECT_EQ(msg.markings()[0].type(), 2);
  msg.markings()[0].points()[1].z(7.0);
  const auto back = dds::fromMsg(msg);
  EXPECT_DOUBLE_EQ(back.stamp, 5.5);
  ASSERT_EQ(back.markings.size(), 1U);
  EXPECT_EQ(back.markings[0].type, core::MarkingType::Dashed);
  EXPECT_EQ(back.markings[0].confidence, 0.75F);
  EXPECT_EQ(back.markings[0].points, m.points);
}

TEST(Convert, UnknownMarkingTypeValuesBecomeUnknown) {
  lanegeo_msgs::msg::LaneMarkingArray msg;
  lanegeo_msgs::msg::LaneMarking m;
  m.type(17);
  msg.markings().push_back(m);
  EXPECT_EQ(dds::fromMsg(msg).markings[0].type, core::MarkingType::Unknown);
}

}  // namespace
