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
#include "dds_listeners.hpp"
#include "report_msgs.hpp"

namespace lanegeo::service {

namespace {

namespace fdds = eprosima::fastdds::dds;

}  // namespace

struct ServiceNode::Impl {
  std::unique_ptr<dds::Participant> participant;
  std::unique_ptr<fdds::DataReaderListener> odometry_listener, markings_listener, request_listener;
  ReplyMatchListener reply_listener;
  fdds::DataWriter* pose_writer = nullptr;
  fdds::DataWriter* status_writer = nullptr;
  fdds::DataWriter* diagnostics_writer = nullptr;
  fdds::DataWriter* reply_writer = nullptr;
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

  // Writers first: a client that discovers the readers finds the outputs too.
  impl_->pose_writer = &p.createWriter(
      p.topic<geometry_msgs::msg::PoseWithCovarianceStampedPubSubType>(dds::topicName(ns, dds::names::kPose)),
      dds::poseWriterQos());
  impl_->status_writer = &p.createWriter(
      p.topic<lanegeo_msgs::msg::LocalizationStatusPubSubType>(dds::topicName(ns, dds::names::kStatus)),
      dds::statusWriterQos());
  impl_->diagnostics_writer = &p.createWriter(
      p.topic<diagnostic_msgs::msg::DiagnosticArrayPubSubType>(dds::topicName(ns, dds::names::kDiagnostics)),
      dds::diagnosticsWriterQos());
  impl_->reply_writer = &p.createWriter(
      p.topic<lanegeo_msgs::srv::LoadMap_ResponsePubSubType>(dds::replyTopicName(ns, dds::names::kLoadMap)),
      dds::serviceWriterQos(), &impl_->reply_listener);

  impl_->odometry_listener = makeListener<nav_msgs::msg::Odometry>(
      [f = cb.on_odometry](const nav_msgs::msg::Odometry& m, const fdds::SampleInfo&) {
        f(dds::fromOdometryMsg(m));
      });
  impl_->markings_listener = makeListener<lanegeo_msgs::msg::LaneMarkingArray>(
      [f = cb.on_detections](const lanegeo_msgs::msg::LaneMarkingArray& m, const fdds::SampleInfo&) {
        f(dds::fromMsg(m));
      });
  impl_->request_listener = makeListener<lanegeo_msgs::srv::LoadMap_Request>(
      [f = cb.on_map_request](const lanegeo_msgs::srv::LoadMap_Request& m, const fdds::SampleInfo& info) {
        f(fromRequestMsg(m), replyAddressOf(info));
      });
  p.createReader(p.topic<nav_msgs::msg::OdometryPubSubType>(dds::topicName(ns, dds::names::kOdometry)),
                 dds::odometryReaderQos(input), impl_->odometry_listener.get());
  p.createReader(
      p.topic<lanegeo_msgs::msg::LaneMarkingArrayPubSubType>(dds::topicName(ns, dds::names::kLaneMarkings)),
      dds::laneMarkingsReaderQos(input), impl_->markings_listener.get());
  p.createReader(
      p.topic<lanegeo_msgs::srv::LoadMap_RequestPubSubType>(dds::requestTopicName(ns, dds::names::kLoadMap)),
      dds::serviceReaderQos(), impl_->request_listener.get());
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
