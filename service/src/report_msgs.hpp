// The service's reports as DDS samples, and load_map request ids to and from Fast DDS's
// SampleIdentity: the conversions of the DDS nodes (single-vehicle and fleet), private
// to lanegeo_service.
#pragma once

#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/rtps/common/SampleIdentity.h>

#include "dds_listeners.hpp"
#include "diagnostic_msgs/msg/DiagnosticArray.h"
#include "geometry_msgs/msg/PoseWithCovarianceStamped.h"
#include "lanegeo/service/service_edge.hpp"
#include "lanegeo_msgs/msg/LocalizationStatus.h"
#include "lanegeo_msgs/srv/LoadMap.h"

namespace lanegeo::service {

lanegeo_msgs::msg::LocalizationStatus toStatusMsg(const StatusReport& status);
diagnostic_msgs::msg::DiagnosticArray toDiagnosticsMsg(const DiagnosticsReport& report);
lanegeo_msgs::srv::LoadMap_Response toReplyMsg(const MapReply& reply);

RequestId toRequestId(const eprosima::fastrtps::rtps::SampleIdentity& identity);
eprosima::fastrtps::rtps::SampleIdentity toSampleIdentity(const RequestId& id);
/// The reply address of a load_map request (rmw_fastrtps): the client puts its reply
/// reader's GUID in related_sample_identity; the reply goes to {that GUID, this request's
/// sequence number}.
RequestId replyAddressOf(const eprosima::fastdds::dds::SampleInfo& info);
MapRequest fromRequestMsg(const lanegeo_msgs::srv::LoadMap_Request& msg);
/// An initialpose sample: stamp, frame_id, planar pose and its (x, y, yaw) covariance.
InitialPoseRequest fromInitialPoseMsg(const geometry_msgs::msg::PoseWithCovarianceStamped& msg);
/// Waits (at most `wait`) until the client's reply reader is matched, then writes the
/// reply to it. Returns false when it never matched (the reply is still written).
bool writeReply(eprosima::fastdds::dds::DataWriter& writer, ReplyMatchListener& matches,
                const RequestId& request, const MapReply& reply, std::chrono::milliseconds wait);

}  // namespace lanegeo::service
