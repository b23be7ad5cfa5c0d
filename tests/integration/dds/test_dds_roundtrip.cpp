// DDS round trip between two participants of one process over the loopback profile:
// every field of a 600-point LaneMarkingArray and of a PoseWithCovarianceStamped survives.
#include <gtest/gtest.h>

#include "dds_test_support.hpp"
#include "geometry_msgs/msg/PoseWithCovarianceStampedPubSubTypes.h"
#include "lanegeo/dds/participant.hpp"
#include "lanegeo/dds/topics.hpp"
#include "lanegeo_msgs/msg/LaneMarkingArrayPubSubTypes.h"

namespace {

namespace fdds = eprosima::fastdds::dds;
using lanegeo::dds::Participant;
using lanegeo::dds::ParticipantOptions;

class DdsRoundTrip : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { lanegeo::test::disableIntraprocessDelivery(); }

  ParticipantOptions options(const char* name) const {
    ParticipantOptions o;
    o.domain_id = lanegeo::test::testDomain();
    o.name = name;
    return o;
  }

  /// Writes `sent` from one participant and returns what the other one received.
  template <class PubSubType, class Msg>
  Msg roundTrip(const std::string& topic_name, const Msg& sent) {
    Participant tx(options("roundtrip_tx"));
    Participant rx(options("roundtrip_rx"));
    using lanegeo::dds::Reliability;
    auto& reader = rx.createReader(rx.topic<PubSubType>(topic_name),
                                   lanegeo::dds::readerQos(Reliability::Reliable, 10));
    auto& writer = tx.createWriter(tx.topic<PubSubType>(topic_name),
                                   lanegeo::dds::writerQos(Reliability::Reliable, 10));
    EXPECT_TRUE(lanegeo::test::waitForMatch(writer, 1)) << "no reader matched on " << topic_name;
    Msg copy = sent;
    EXPECT_EQ(writer.write(&copy), true);
    Msg received;
    EXPECT_TRUE(lanegeo::test::takeOne(reader, received)) << "nothing received on " << topic_name;
    return received;
  }
};

TEST_F(DdsRoundTrip, LaneMarkingArrayWith600PointsSurvivesEveryField) {
  lanegeo_msgs::msg::LaneMarkingArray sent;
  sent.header().stamp().sec(1700000000);
  sent.header().stamp().nanosec(123456789U);
  sent.header().frame_id("base_link");
  for (int m = 0; m < 6; ++m) {
    lanegeo_msgs::msg::LaneMarking marking;
    marking.type(static_cast<std::uint8_t>(m % 3));
    marking.confidence(0.25F + 0.125F * static_cast<float>(m));
    for (int i = 0; i < 100; ++i) {
      geometry_msgs::msg::Point p;
      p.x(3.0 + 0.27 * i + 1e-9 * m);
      p.y(-12.0 + 4.1 * m - 0.013 * i);
      p.z(0.001 * (i - 50));
      marking.points().push_back(p);
    }
    sent.markings().push_back(marking);
  }
  const auto got = roundTrip<lanegeo_msgs::msg::LaneMarkingArrayPubSubType>(
      "rt/lane_markings", sent);
  EXPECT_EQ(got.header().stamp().sec(), 1700000000);
  EXPECT_EQ(got.header().stamp().nanosec(), 123456789U);
  EXPECT_EQ(got.header().frame_id(), "base_link");
  ASSERT_EQ(got.markings().size(), 6U);
  std::size_t points = 0;
  for (std::size_t m = 0; m < 6; ++m) {
    const auto& a = sent.markings()[m];
    const auto& b = got.markings()[m];
    EXPECT_EQ(b.type(), a.type());
    EXPECT_EQ(b.confidence(), a.confidence());
    ASSERT_EQ(b.points().size(), a.points().size());
    for (std::size_t i = 0; i < a.points().size(); ++i, ++points) {
      EXPECT_EQ(b.points()[i].x(), a.points()[i].x());  // CDR copies doubles bit for bit
      EXPECT_EQ(b.points()[i].y(), a.points()[i].y());
      EXPECT_EQ(b.points()[i].z(), a.points()[i].z());
    }
  }
  EXPECT_EQ(points, 600U);
}

TEST_F(DdsRoundTrip, PoseWithCovarianceStampedSurvivesEveryField) {
  geometry_msgs::msg::PoseWithCovarianceStamped sent;
  sent.header().stamp().sec(-5);
  sent.header().stamp().nanosec(999999999U);
  sent.header().frame_id("map");
  sent.pose().pose().position().x(512345.125);
  sent.pose().pose().position().y(-5412345.5);
  sent.pose().pose().position().z(0.75);
  sent.pose().pose().orientation().x(0.1);
  sent.pose().pose().orientation().y(-0.2);
  sent.pose().pose().orientation().z(0.3);
  sent.pose().pose().orientation().w(0.9);
  for (std::size_t i = 0; i < 36; ++i) {
    sent.pose().covariance()[i] = 0.5 * static_cast<double>(i) - 3.0;
  }
  const auto got = roundTrip<geometry_msgs::msg::PoseWithCovarianceStampedPubSubType>(
      "rt/georeferenced_pose", sent);
  EXPECT_EQ(got.header().stamp().sec(), -5);
  EXPECT_EQ(got.header().stamp().nanosec(), 999999999U);
  EXPECT_EQ(got.header().frame_id(), "map");
  EXPECT_EQ(got.pose().pose().position().x(), 512345.125);
  EXPECT_EQ(got.pose().pose().position().y(), -5412345.5);
  EXPECT_EQ(got.pose().pose().position().z(), 0.75);
  EXPECT_EQ(got.pose().pose().orientation().x(), 0.1);
  EXPECT_EQ(got.pose().pose().orientation().y(), -0.2);
  EXPECT_EQ(got.pose().pose().orientation().z(), 0.3);
  EXPECT_EQ(got.pose().pose().orientation().w(), 0.9);
  for (std::size_t i = 0; i < 36; ++i) {
    EXPECT_EQ(got.pose().covariance()[i], 0.5 * static_cast<double>(i) - 3.0) << "index " << i;
  }
}

}  // namespace
