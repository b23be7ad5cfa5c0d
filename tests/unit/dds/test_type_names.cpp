// The generated types register under the names rmw_fastrtps uses for ROS 2 types.
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <gtest/gtest.h>

#include "builtin_interfaces/msg/TimePubSubTypes.h"
#include "diagnostic_msgs/msg/DiagnosticArrayPubSubTypes.h"
#include "geometry_msgs/msg/PoseWithCovarianceStampedPubSubTypes.h"
#include "geometry_msgs/msg/TwistWithCovariancePubSubTypes.h"
#include "lanegeo_msgs/msg/LaneMarkingArrayPubSubTypes.h"
#include "lanegeo_msgs/msg/LocalizationStatusPubSubTypes.h"
#include "lanegeo_msgs/srv/LoadMapPubSubTypes.h"
#include "nav_msgs/msg/OdometryPubSubTypes.h"
#include "std_msgs/msg/HeaderPubSubTypes.h"
#include "tf2_msgs/msg/TFMessagePubSubTypes.h"

namespace {

template <class T>
std::string typeName() {
  eprosima::fastdds::dds::TypeSupport t(new T());
  return t.get_type_name();
}

TEST(TypeNames, AreTheRos2RmwFastrtpsNames) {
  EXPECT_EQ(typeName<builtin_interfaces::msg::TimePubSubType>(), "builtin_interfaces::msg::dds_::Time_");
  EXPECT_EQ(typeName<std_msgs::msg::HeaderPubSubType>(), "std_msgs::msg::dds_::Header_");
  EXPECT_EQ(typeName<geometry_msgs::msg::PoseWithCovarianceStampedPubSubType>(),
            "geometry_msgs::msg::dds_::PoseWithCovarianceStamped_");
  EXPECT_EQ(typeName<geometry_msgs::msg::TwistWithCovariancePubSubType>(),
            "geometry_msgs::msg::dds_::TwistWithCovariance_");
  EXPECT_EQ(typeName<nav_msgs::msg::OdometryPubSubType>(), "nav_msgs::msg::dds_::Odometry_");
  EXPECT_EQ(typeName<tf2_msgs::msg::TFMessagePubSubType>(), "tf2_msgs::msg::dds_::TFMessage_");
  EXPECT_EQ(typeName<diagnostic_msgs::msg::DiagnosticArrayPubSubType>(),
            "diagnostic_msgs::msg::dds_::DiagnosticArray_");
  EXPECT_EQ(typeName<lanegeo_msgs::msg::LaneMarkingArrayPubSubType>(),
            "lanegeo_msgs::msg::dds_::LaneMarkingArray_");
  EXPECT_EQ(typeName<lanegeo_msgs::msg::LocalizationStatusPubSubType>(),
            "lanegeo_msgs::msg::dds_::LocalizationStatus_");
  EXPECT_EQ(typeName<lanegeo_msgs::srv::LoadMap_RequestPubSubType>(),
            "lanegeo_msgs::srv::dds_::LoadMap_Request_");
  EXPECT_EQ(typeName<lanegeo_msgs::srv::LoadMap_ResponsePubSubType>(),
            "lanegeo_msgs::srv::dds_::LoadMap_Response_");
}

TEST(TypeNames, ConstantsHaveTheirSpecifiedValues) {
  EXPECT_EQ(lanegeo_msgs::msg::LaneMarking_Constants::DASHED, 2);
  EXPECT_EQ(lanegeo_msgs::msg::LocalizationStatus_Constants::LOST, 3);
  EXPECT_EQ(lanegeo_msgs::srv::LoadMap_Response_Constants::PERMISSION_DENIED, 3);
  EXPECT_EQ(lanegeo_msgs::srv::LoadMap_Response_Constants::UNDEFINED_FAILURE, 255);
}

}  // namespace
