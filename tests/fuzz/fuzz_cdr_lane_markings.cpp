// libFuzzer target: a lanegeo_msgs/LaneMarkingArray sample (CDR payload) through the
// service's type support and dds::fromMsg. Oracle: the frame keeps every marking and
// point of the message, and its stamp is finite.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "cdr_fuzz.hpp"
#include "lanegeo/dds/convert.hpp"
#include "lanegeo/dds/type_support.hpp"
#include "lanegeo_msgs/msg/LaneMarkingArrayPubSubTypes.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static lanegeo::dds::GuardedTypeSupport<lanegeo_msgs::msg::LaneMarkingArrayPubSubType> type;
  lanegeo_msgs::msg::LaneMarkingArray msg;
  if (!lanegeo::fuzz::deserializeSample(type, data, size, msg)) return 0;
  const lanegeo::core::DetectionFrame frame = lanegeo::dds::fromMsg(msg);
  if (!std::isfinite(frame.stamp) || frame.markings.size() != msg.markings().size()) std::abort();
  for (std::size_t i = 0; i < frame.markings.size(); ++i) {
    if (frame.markings[i].points.size() != msg.markings()[i].points().size()) std::abort();
  }
  return 0;
}
