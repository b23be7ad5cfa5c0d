#include "lanegeo/service/fleet_node.hpp"

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include <mutex>

#include "dds_listeners.hpp"
#include "diagnostic_msgs/msg/DiagnosticArrayPubSubTypes.h"
#include "geometry_msgs/msg/PoseWithCovarianceStampedPubSubTypes.h"
#include "lanegeo/dds/convert.hpp"
#include "lanegeo/dds/participant.hpp"
#include "lanegeo/dds/topics.hpp"
#include "lanegeo_msgs/msg/LaneMarkingArrayPubSubTypes.h"
#include "lanegeo_msgs/msg/LocalizationStatusPubSubTypes.h"
#include "lanegeo_msgs/srv/LoadMapPubSubTypes.h"
#include "nav_msgs/msg/OdometryPubSubTypes.h"
#include "report_msgs.hpp"
#include "shard_channel.hpp"

namespace lanegeo::service {

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

/// Reports remote lane_markings writers of the LaneMarkingArray type.
class DiscoveryListener : public fdds::DomainParticipantListener {
 public:
  explicit DiscoveryListener(std::function<void(const std::string&)> seen) : seen_(std::move(seen)) {}
  void on_publisher_discovery(fdds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override {
    if (info.status != rtps::WriterDiscoveryInfo::DISCOVERED_WRITER) return;
    if (std::string(info.info.typeName().c_str()) != type_name_) return;
    const std::string ns = vehicleNamespaceOf(info.info.topicName().c_str());
    if (!ns.empty() && seen_) seen_(ns);
  }

 private:
  std::function<void(const std::string&)> seen_;
  const std::string type_name_ = lanegeo_msgs::msg::LaneMarkingArrayPubSubType().getName();
};

/// One vehicle's entities; the destructor deletes them (readers first).
class VehicleNode : public SessionOutput {
 public:
  VehicleNode(dds::Participant& p, std::mutex& mutex, const ServiceConfig& config, const std::string& ns,
              VehicleCallbacks cb)
      : p_(p), mutex_(mutex), frame_id_(config.frame_id) {
    const auto input = config.reliable_inputs ? dds::Reliability::Reliable : dds::Reliability::BestEffort;
    topics_ = {dds::topicName(ns, dds::names::kPose), dds::topicName(ns, dds::names::kStatus),
               dds::topicName(ns, dds::names::kOdometry), dds::topicName(ns, dds::names::kLaneMarkings)};
    odometry_listener_ = makeListener<nav_msgs::msg::Odometry>(
        [f = cb.on_odometry](const nav_msgs::msg::Odometry& m, const fdds::SampleInfo&) {
          f(dds::fromOdometryMsg(m));
        });
    markings_listener_ = makeListener<lanegeo_msgs::msg::LaneMarkingArray>(
        [f = cb.on_detections](const lanegeo_msgs::msg::LaneMarkingArray& m, const fdds::SampleInfo&) {
          f(dds::fromMsg(m));
        });
    std::lock_guard<std::mutex> lock(mutex_);
    pose_writer_ = &p.createWriter(p.topic<geometry_msgs::msg::PoseWithCovarianceStampedPubSubType>(topics_[0]),
                                   dds::poseWriterQos());
    status_writer_ = &p.createWriter(p.topic<lanegeo_msgs::msg::LocalizationStatusPubSubType>(topics_[1]),
                                     dds::statusWriterQos());
    odometry_reader_ = &p.createReader(p.topic<nav_msgs::msg::OdometryPubSubType>(topics_[2]),
                                       dds::odometryReaderQos(input), odometry_listener_.get());
    markings_reader_ = &p.createReader(p.topic<lanegeo_msgs::msg::LaneMarkingArrayPubSubType>(topics_[3]),
                                       dds::laneMarkingsReaderQos(input), markings_listener_.get());
  }
  ~VehicleNode() override {
    std::lock_guard<std::mutex> lock(mutex_);
    p_.deleteReader(*markings_reader_);
    p_.deleteReader(*odometry_reader_);
    p_.deleteWriter(*status_writer_);
    p_.deleteWriter(*pose_writer_);
    for (const auto& t : topics_) p_.deleteTopic(t);
  }
  void publishPose(const core::Estimate& e) override {
    auto msg = dds::toPoseMsg({e.stamp, e.pose}, e.covariance, frame_id_);
    pose_writer_->write(&msg);
  }
  void publishStatus(const StatusReport& s) override {
    auto msg = toStatusMsg(s);
    status_writer_->write(&msg);
  }

 private:
  dds::Participant& p_;
  std::mutex& mutex_;
  std::string frame_id_;
  std::vector<std::string> topics_;
  std::unique_ptr<fdds::DataReaderListener> odometry_listener_, markings_listener_;
  fdds::DataWriter* pose_writer_ = nullptr;
  fdds::DataWriter* status_writer_ = nullptr;
  fdds::DataReader* odometry_reader_ = nullptr;
  fdds::DataReader* markings_reader_ = nullptr;
};

class FleetNode : public FleetEdge {
 public:
  FleetNode(const ServiceConfig& config, FleetCallbacks cb)
      : config_(config), discovery_(std::move(cb.on_vehicle_seen)) {
    const std::string ns = dds::normaliseNamespace(config.ns);
    dds::ParticipantOptions options;
    options.profile_file = config.dds_profile;
    options.domain_id = config.domain_id;
    options.name = "lanegeo_fleet" + ns;
    participant_ = std::make_unique<dds::Participant>(options, &discovery_, fdds::StatusMask::none());
    auto& p = *participant_;
    shards_ = std::make_unique<ShardChannel>(p, mutex_, config, cb);
    std::lock_guard<std::mutex> lock(mutex_);
    diagnostics_writer_ = &p.createWriter(
        p.topic<diagnostic_msgs::msg::DiagnosticArrayPubSubType>(dds::topicName(ns, dds::names::kDiagnostics)),
        dds::diagnosticsWriterQos());
    reply_writer_ = &p.createWriter(
        p.topic<lanegeo_msgs::srv::LoadMap_ResponsePubSubType>(dds::replyTopicName(ns, dds::names::kLoadMap)),
        dds::serviceWriterQos(), &reply_listener_);
    request_listener_ = makeListener<lanegeo_msgs::srv::LoadMap_Request>(
        [f = cb.on_map_request](const lanegeo_msgs::srv::LoadMap_Request& m, const fdds::SampleInfo& info) {
        f(fromRequestMsg(m), replyAddressOf(info));
        });
    p.createReader(
        p.topic<lanegeo_msgs::srv::LoadMap_RequestPubSubType>(dds::requestTopicName(ns, dds::names::kLoadMap)),
        dds::serviceReaderQos(), request_listener_.get());
  }
  ~FleetNode() override { participant_.reset(); }

  std::unique_ptr<SessionOutput> addVehicle(const std::string& ns, VehicleCallbacks cb) override {
    return std::make_unique<VehicleNode>(*participant_, mutex_, config_, ns, std::move(cb));
  }
  void publishDiagnostics(const std::vector<DiagnosticsReport>& reports) override {
    diagnostic_msgs::msg::DiagnosticArray msg;
    for (const auto& r : reports) {
      auto one = toDiagnosticsMsg(r);
      if (msg.status().empty()) msg.header(one.header());
      msg.status().push_back(one.status().front());
    }
    diagnostics_writer_->write(&msg);
  }
  void publishSnapshot(const VehicleSnapshot& snapshot) override { shards_->publish(snapshot); }
  bool sendReply(const RequestId& request, const MapReply& reply, std::chrono::milliseconds wait) override {
    return writeReply(*reply_writer_, reply_listener_, request, reply, wait);
  }
  std::string describe() const override { return participant_->profilePath(); }

 private:
  const ServiceConfig& config_;
  DiscoveryListener discovery_;
  std::mutex mutex_;  // entity creation and deletion
  ReplyMatchListener reply_listener_;
  std::unique_ptr<fdds::DataReaderListener> request_listener_;
  std::unique_ptr<ShardChannel> shards_;  // before participant_: its listeners outlive the readers
  std::unique_ptr<dds::Participant> participant_;
  fdds::DataWriter* diagnostics_writer_ = nullptr;
  fdds::DataWriter* reply_writer_ = nullptr;
};

}  // namespace

std::string vehicleNamespaceOf(const std::string& topic_name) {
  const std::string prefix = "rt/";
  const std::string suffix = std::string("/") + dds::names::kLaneMarkings;
  if (topic_name.size() <= prefix.size() + suffix.size()) return "";
  if (topic_name.compare(0, prefix.size(), prefix) != 0) return "";
  if (topic_name.compare(topic_name.size() - suffix.size(), suffix.size(), suffix) != 0) return "";
  try {
    return dds::normaliseNamespace(
        topic_name.substr(prefix.size(), topic_name.size() - prefix.size() - suffix.size()));
  } catch (const std::invalid_argument&) {
    return "";
  }
}

std::unique_ptr<FleetEdge> makeDdsFleetEdge(const ServiceConfig& config, FleetCallbacks callbacks) {
  return std::make_unique<FleetNode>(config, std::move(callbacks));
}

}  // namespace lanegeo::service
