// libFuzzer target: a nav_msgs/Odometry sample (CDR payload) through the service's type
// support, dds::fromOdometryMsg and the service's odometry buffer (what the odometry
// listener and the worker do with it).
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "cdr_fuzz.hpp"
#include "lanegeo/dds/convert.hpp"
#include "lanegeo/dds/type_support.hpp"
#include "lanegeo/service/odometry_buffer.hpp"
#include "nav_msgs/msg/OdometryPubSubTypes.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static lanegeo::dds::GuardedTypeSupport<nav_msgs::msg::OdometryPubSubType> type;
  nav_msgs::msg::Odometry msg;
  if (!lanegeo::fuzz::deserializeSample(type, data, size, msg)) return 0;
  const lanegeo::core::StampedPose pose = lanegeo::dds::fromOdometryMsg(msg);
  lanegeo::service::OdometryBuffer buffer(lanegeo::service::OdometryConfig{});
  const auto pushed = buffer.push(pose);
  if (pushed == lanegeo::service::OdometryPush::Accepted) {
    (void)buffer.priorAt(pose.stamp);
    if (buffer.size() != 1) std::abort();
  }
  return 0;
}
