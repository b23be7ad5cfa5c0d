#include "report_msgs.hpp"

#include <cmath>
#include <cstring>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/rtps/common/WriteParams.h>

#include "lanegeo/dds/convert.hpp"

namespace lanegeo::service {

namespace {

namespace rtps = eprosima::fastrtps::rtps;

void setStamp(std_msgs::msg::Header& h, double stamp) {
  h.stamp(dds::toTimeMsg(std::isfinite(stamp) ? stamp : 0.0));
}

}  // namespace

lanegeo_msgs::msg::LocalizationStatus toStatusMsg(const StatusReport& r) {
  lanegeo_msgs::msg::LocalizationStatus s;
  setStamp(s.header(), r.stamp);
  s.header().frame_id("base_link");
  s.state(static_cast<std::uint8_t>(r.state));
  s.reason(r.reason);
  s.frames_dropped(r.frames_dropped);
  s.pseudo_entropy(r.pseudo_entropy_per_m);
  s.search_x_m(r.search_area.x_m);
  s.search_y_m(r.search_area.y_m);
  s.search_yaw_rad(r.search_area.yaw_rad);
  s.detection_points(r.detection_points);
  s.map_points(r.map_points);
  s.inliers(r.inliers);
  s.correction_x_m(r.correction.x);
  s.correction_y_m(r.correction.y);
  s.correction_yaw_rad(r.correction.yaw);
  s.processing_time_ms(r.processing_time_ms);
  return s;
}

diagnostic_msgs::msg::DiagnosticArray toDiagnosticsMsg(const DiagnosticsReport& r) {
  diagnostic_msgs::msg::DiagnosticStatus st;
  st.name(r.name);
  st.hardware_id(r.hardware_id);
  st.level(r.level);
  st.message(r.message);
  for (const auto& [key, value] : r.values) {
    diagnostic_msgs::msg::KeyValue kv;
    kv.key(key);
    kv.value(value);
    st.values().push_back(kv);
  }
  diagnostic_msgs::msg::DiagnosticArray out;
  setStamp(out.header(), r.stamp);
  out.status().push_back(st);
  return out;
}

lanegeo_msgs::srv::LoadMap_Response toReplyMsg(const MapReply& reply) {
  lanegeo_msgs::srv::LoadMap_Response response;
  response.result(static_cast<std::uint8_t>(reply.result));
  response.message(reply.message);
  response.markings(reply.markings);
  response.length_m(reply.length_m);
  return response;
}

RequestId toRequestId(const rtps::SampleIdentity& identity) {
  RequestId id;
  const rtps::GUID_t& guid = identity.writer_guid();
  std::memcpy(id.client_guid.data(), guid.guidPrefix.value, rtps::GuidPrefix_t::size);
  std::memcpy(id.client_guid.data() + rtps::GuidPrefix_t::size, guid.entityId.value,
              rtps::EntityId_t::size);
  id.sequence = identity.sequence_number().to64long();
  return id;
}

rtps::SampleIdentity toSampleIdentity(const RequestId& id) {
  rtps::GUID_t guid;
  std::memcpy(guid.guidPrefix.value, id.client_guid.data(), rtps::GuidPrefix_t::size);
  std::memcpy(guid.entityId.value, id.client_guid.data() + rtps::GuidPrefix_t::size,
              rtps::EntityId_t::size);
  rtps::SampleIdentity identity;
  identity.writer_guid(guid);
  identity.sequence_number(rtps::SequenceNumber_t(id.sequence));
  return identity;
}

RequestId replyAddressOf(const eprosima::fastdds::dds::SampleInfo& info) {
  rtps::SampleIdentity id = info.sample_identity;
  if (info.related_sample_identity.writer_guid() != rtps::GUID_t::unknown()) {
    id.writer_guid(info.related_sample_identity.writer_guid());
  }
  return toRequestId(id);
}

MapRequest fromRequestMsg(const lanegeo_msgs::srv::LoadMap_Request& m) {
  return MapRequest{m.map_url(), m.format(), m.origin_lat(), m.origin_lon()};
}

bool writeReply(eprosima::fastdds::dds::DataWriter& writer, ReplyMatchListener& matches,
                const RequestId& request, const MapReply& reply, std::chrono::milliseconds wait) {
  const rtps::SampleIdentity identity = toSampleIdentity(request);
  const bool matched = matches.waitFor(identity.writer_guid(), wait);
  rtps::WriteParams params;
  params.related_sample_identity(identity);
  auto response = toReplyMsg(reply);
  writer.write(&response, params);
  return matched;
}

InitialPoseRequest fromInitialPoseMsg(const geometry_msgs::msg::PoseWithCovarianceStamped& m) {
  InitialPoseRequest r;
  const core::StampedPose p = dds::fromPoseMsg(m, &r.covariance);
  r.stamp = p.stamp;
  r.pose = p.pose;
  r.frame_id = m.header().frame_id();
  return r;
}

}  // namespace lanegeo::service
