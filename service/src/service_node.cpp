#include "lanegeo/service/service_node.hpp"

#include "diagnostic_msgs/msg/DiagnosticArrayPubSubTypes.h"
#include "geometry_msgs/msg/PoseWithCovarianceStampedPubSubTypes.h"
#include "lanegeo/dds/convert.hpp"
#include "lanegeo/dds/participant.hpp"
#include "lanegeo/dds/topics.hpp"
#include "lanegeo_msgs/msg/LaneMarkingArrayPubSubTypes.h"
#include "lanegeo_msgs/msg/LocalizationStatusPubSubTypes.h"
#include "lanegeo_msgs/srv/LoadMapPubSubTypes.h"
#include "nav_msgs/msg/OdometryPubSubTypes.h"
#include "tf2_msgs/msg/TFMessagePubSubTypes.h"
#include "visualization_msgs/msg/MarkerArrayPubSubTypes.h"
#include "lanegeo/service/topic_names.hpp"
#include "dds_listeners.hpp"
#include "marker_msgs.hpp"
#include "report_msgs.hpp"

namespace lanegeo::service {

namespace {

namespace fdds = eprosima::fastdds::dds;

}  // namespace

struct ServiceNode::Impl {
  std::unique_ptr<dds::Participant> participant;
  std::unique_ptr<fdds::DataReaderListener> odometry_listener, markings_listener, request_listener,
      initial_pose_listener;
  ReplyMatchListener reply_listener;
  fdds::DataWriter* pose_writer = nullptr;
  fdds::DataWriter* status_writer = nullptr;
  fdds::DataWriter* diagnostics_writer = nullptr;
  fdds::DataWriter* reply_writer = nullptr;
  fdds::DataWriter* tf_writer = nullptr;  // null: frames.publish off
  fdds::DataWriter* markers_writer = nullptr;  // null: markers off
  std::string frame_id;
};

ServiceNode::ServiceNode(const ServiceConfig& config, EdgeCallbacks cb) : impl_(new Impl) {
  const std::string ns = dds::normaliseNamespace(config.ns);
  dds::ParticipantOptions options;
  options.profile_file = config.dds_profile;
  options.domain_id = config.domain_id;
  options.name = "lanegeo_service" + ns;
  impl_->participant = std::make_unique<dds::Participant>(options);
  impl_->frame_id = config.frame_id;
  auto& p = *impl_->participant;
  const auto input = config.reliable_inputs ? dds::Reliability::Reliable : dds::Reliability::BestEffort;

  const TopicNames t = resolveTopics(config, ns);
  // Writers first: a client that discovers the readers finds the outputs too.
  impl_->pose_writer = &p.createWriter(p.topic<geometry_msgs::msg::PoseWithCovarianceStampedPubSubType>(t.pose),
                                       dds::poseWriterQos());
  impl_->status_writer =
      &p.createWriter(p.topic<lanegeo_msgs::msg::LocalizationStatusPubSubType>(t.status), dds::statusWriterQos());
  impl_->diagnostics_writer = &p.createWriter(
      p.topic<diagnostic_msgs::msg::DiagnosticArrayPubSubType>(t.diagnostics), dds::diagnosticsWriterQos());
  impl_->reply_writer = &p.createWriter(p.topic<lanegeo_msgs::srv::LoadMap_ResponsePubSubType>(t.load_map_reply),
                                        dds::serviceWriterQos(), &impl_->reply_listener);
  if (config.frames.publish != TfPublish::Off)
    impl_->tf_writer = &p.createWriter(p.topic<tf2_msgs::msg::TFMessagePubSubType>(t.tf), dds::tfWriterQos());
  if (config.markers.enabled)
    impl_->markers_writer = &p.createWriter(p.topic<visualization_msgs::msg::MarkerArrayPubSubType>(t.markers),
                                            dds::markersWriterQos());

  impl_->odometry_listener = makeListener<nav_msgs::msg::Odometry>(
      [f = cb.on_odometry](const nav_msgs::msg::Odometry& m, const fdds::SampleInfo&) {
        f(dds::fromOdometryMsg(m));
      },
      cb.on_odometry_lost);
  impl_->markings_listener = makeListener<lanegeo_msgs::msg::LaneMarkingArray>(
      [f = cb.on_detections](const lanegeo_msgs::msg::LaneMarkingArray& m, const fdds::SampleInfo&) {
        f(dds::fromMsg(m));
      },
      cb.on_detections_lost);
  impl_->request_listener = makeListener<lanegeo_msgs::srv::LoadMap_Request>(
      [f = cb.on_map_request](const lanegeo_msgs::srv::LoadMap_Request& m, const fdds::SampleInfo& info) {
        f(fromRequestMsg(m), replyAddressOf(info));
      });
  impl_->initial_pose_listener = makeListener<geometry_msgs::msg::PoseWithCovarianceStamped>(
      [f = cb.on_initial_pose](const geometry_msgs::msg::PoseWithCovarianceStamped& m, const fdds::SampleInfo&) {
        if (f) f(fromInitialPoseMsg(m));
      });
  p.createReader(p.topic<nav_msgs::msg::OdometryPubSubType>(t.odometry), dds::odometryReaderQos(input),
                 impl_->odometry_listener.get());
  p.createReader(p.topic<lanegeo_msgs::msg::LaneMarkingArrayPubSubType>(t.lane_markings),
                 dds::laneMarkingsReaderQos(input), impl_->markings_listener.get());
  p.createReader(p.topic<lanegeo_msgs::srv::LoadMap_RequestPubSubType>(t.load_map_request), dds::serviceReaderQos(),
                 impl_->request_listener.get());
  // The topic may be the pose's own (a remap): one topic, one type.
  p.createReader(p.topic<geometry_msgs::msg::PoseWithCovarianceStampedPubSubType>(t.initialpose),
                 dds::initialPoseReaderQos(), impl_->initial_pose_listener.get());
}

// The participant (and with it every reader) goes first, so no listener runs while the
// listener objects are destroyed.
ServiceNode::~ServiceNode() { impl_->participant.reset(); }

void ServiceNode::publishPose(const core::Estimate& e) {
  auto msg = dds::toPoseMsg({e.stamp, e.pose}, e.covariance, impl_->frame_id);
  impl_->pose_writer->write(&msg);
}

void ServiceNode::publishStatus(const StatusReport& status) {
  auto msg = toStatusMsg(status);
  impl_->status_writer->write(&msg);
}

void ServiceNode::publishTransform(const TransformReport& t) {
  if (impl_->tf_writer == nullptr) return;
  auto msg = dds::toTfMsg(t.stamp, t.parent, t.child, t.transform);
  impl_->tf_writer->write(&msg);
}

void ServiceNode::publishMarkers(const MarkerReport& markers) {
  if (impl_->markers_writer == nullptr) return;
  auto msg = toMarkerArrayMsg(markers);
  impl_->markers_writer->write(&msg);
}

void ServiceNode::publishDiagnostics(const DiagnosticsReport& diagnostics) {
  auto msg = toDiagnosticsMsg(diagnostics);
  impl_->diagnostics_writer->write(&msg);
}

bool ServiceNode::sendReply(const RequestId& request, const MapReply& reply,
                            std::chrono::milliseconds wait) {
  return writeReply(*impl_->reply_writer, impl_->reply_listener, request, reply, wait);
}

std::string ServiceNode::describe() const { return impl_->participant->profilePath(); }

std::unique_ptr<ServiceEdge> makeDdsEdge(const ServiceConfig& config, EdgeCallbacks callbacks) {
  return std::make_unique<ServiceNode>(config, std::move(callbacks));
}

}  // namespace lanegeo::service
