// ROS 2 names to DDS topics (rmw_fastrtps conventions) and the QoS table.
#include <gtest/gtest.h>

#include "lanegeo/dds/topics.hpp"

namespace {

using namespace lanegeo::dds;
namespace fdds = eprosima::fastdds::dds;

TEST(Topics, NamespacesAreNormalisedOrRejected) {
  EXPECT_EQ(normaliseNamespace(""), "");
  EXPECT_EQ(normaliseNamespace("/"), "");
  EXPECT_EQ(normaliseNamespace("car7"), "/car7");
  EXPECT_EQ(normaliseNamespace("/fleet/car_7"), "/fleet/car_7");
  EXPECT_THROW(normaliseNamespace("/car7/"), std::invalid_argument);
  EXPECT_THROW(normaliseNamespace("a//b"), std::invalid_argument);
  EXPECT_THROW(normaliseNamespace("/7car"), std::invalid_argument);
  EXPECT_THROW(normaliseNamespace("car-7"), std::invalid_argument);
}

TEST(Topics, RosNamesMapToRmwFastrtpsTopics) {
  EXPECT_EQ(topicName("", names::kOdometry), "rt/odometry");
  EXPECT_EQ(topicName("/car7", names::kStatus), "rt/car7/lanegeo/status");
  EXPECT_EQ(topicName("/car7", names::kDiagnostics), "rt/diagnostics");  // absolute
  EXPECT_EQ(requestTopicName("", names::kLoadMap), "rq/load_mapRequest");
  EXPECT_EQ(replyTopicName("/car7", names::kLoadMap), "rr/car7/load_mapReply");
}

TEST(Topics, QosFollowsTheInterfaceTable) {
  EXPECT_EQ(odometryReaderQos().reliability().kind, fdds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(odometryReaderQos().history().depth, 50);
  EXPECT_EQ(laneMarkingsReaderQos().history().depth, 5);
  EXPECT_EQ(laneMarkingsReaderQos(Reliability::Reliable).reliability().kind,
            fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(poseWriterQos().reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(poseWriterQos().durability().kind, fdds::VOLATILE_DURABILITY_QOS);
  EXPECT_EQ(poseWriterQos().history().depth, 10);
  EXPECT_EQ(statusWriterQos().reliability().kind, fdds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(diagnosticsWriterQos().reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(serviceReaderQos().history().kind, fdds::KEEP_LAST_HISTORY_QOS);
  EXPECT_EQ(serviceWriterQos().history().depth, 10);
}

}  // namespace
