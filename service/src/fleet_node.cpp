#include "lanegeo/service/fleet_node.hpp"

#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>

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
#include "tf2_msgs/msg/TFMessagePubSubTypes.h"
#include "visualization_msgs/msg/MarkerArrayPubSubTypes.h"
#include "marker_msgs.hpp"
#include "report_msgs.hpp"
#include "shard_channel.hpp"

namespace lanegeo::service {

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

/// A vehicle's endpoints allocate their samples on demand and reuse them
/// (DYNAMIC_REUSABLE) instead of preallocating every KEEP_LAST slot
/// (PREALLOCATED_WITH_REALLOC, the single-vehicle service's and rmw_fastrtps's policy): a
/// fleet has hundreds of them. `lanegeo fleet-sim`, 16 vehicles on town-rural-hd: 5.7 ->
/// 3.7 MiB of RSS per vehicle (2026-12-17); the policy is local, not matched with peers.
template <class Qos>
Qos onDemand(Qos q) {
  q.endpoint().history_memory_policy = rtps::DYNAMIC_REUSABLE_MEMORY_MODE;
  return q;
}

/// The fleet's one participant receives every vehicle's samples on one UDP socket: a
/// vehicle flooding it (1000 frames/s) filled the OS default receive buffer (208 KiB) while
/// the receive thread waited for a core, and the kernel dropped the other vehicles' frames
/// too (test_fleet_bad_input with best-effort inputs: 1-2 frames of each good vehicle). A
/// UDPv4 transport of the profile without a receiveBufferSize gets this one (the kernel
/// caps it at net.core.rmem_max); the profile's own size, if any, stands.
constexpr std::uint32_t kFleetReceiveBufferBytes = 8U << 20;

void enlargeReceiveBuffers(fdds::DomainParticipantQos& qos) {
  using Udp = eprosima::fastdds::rtps::UDPv4TransportDescriptor;
  for (auto& t : qos.transport().user_transports) {
    const auto udp = std::dynamic_pointer_cast<Udp>(t);  // UDPv6 and the others as the profile has them
    if (!udp || udp->receiveBufferSize != 0) continue;
    auto own = std::make_shared<Udp>(*udp);  // a copy: the profile's descriptor is shared
    own->receiveBufferSize = kFleetReceiveBufferBytes;
    t = own;
  }
}

/// Reports remote lane_markings writers of the LaneMarkingArray type.
class DiscoveryListener : public fdds::DomainParticipantListener {
 public:
  DiscoveryListener(const ServiceConfig& config, std::function<void(const std::string&)> seen)
      : config_(config), seen_(std::move(seen)) {}
  void on_publisher_discovery(fdds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override {
    if (info.status != rtps::WriterDiscoveryInfo::DISCOVERED_WRITER) return;
    if (std::string(info.info.typeName().c_str()) != type_name_) return;
    const std::string ns = vehicleNamespaceOf(info.info.topicName().c_str(), config_);
    if (!ns.empty() && seen_) seen_(ns);
  }

 private:
  const ServiceConfig& config_;
  std::function<void(const std::string&)> seen_;
  const std::string type_name_ = lanegeo_msgs::msg::LaneMarkingArrayPubSubType().getName();
};

/// One vehicle's entities; the destructor deletes them (readers first).
class VehicleNode : public SessionOutput {
 public:
  VehicleNode(dds::Participant& p, std::mutex& mutex, const ServiceConfig& config, const std::string& ns,
              VehicleCallbacks cb)
      : p_(p), mutex_(mutex), frame_id_(config.frame_id) {
    using PoseType = geometry_msgs::msg::PoseWithCovarianceStampedPubSubType;
    const auto input = config.reliable_inputs ? dds::Reliability::Reliable : dds::Reliability::BestEffort;
    const TopicNames t = resolveTopics(config, ns);
    topics_ = {t.pose, t.status, t.odometry, t.lane_markings, t.initialpose};
    odometry_listener_ = makeListener<nav_msgs::msg::Odometry>(
        [f = cb.on_odometry](const nav_msgs::msg::Odometry& m, const fdds::SampleInfo&) {
          f(dds::fromOdometryMsg(m));
        },
        cb.on_odometry_lost);
    markings_listener_ = makeListener<lanegeo_msgs::msg::LaneMarkingArray>(
        [f = cb.on_detections](const lanegeo_msgs::msg::LaneMarkingArray& m, const fdds::SampleInfo&) {
          f(dds::fromMsg(m));
        },
        cb.on_detections_lost);
    initial_pose_listener_ = makeListener<geometry_msgs::msg::PoseWithCovarianceStamped>(
        [f = cb.on_initial_pose](const geometry_msgs::msg::PoseWithCovarianceStamped& m, const fdds::SampleInfo&) {
          if (f) f(fromInitialPoseMsg(m));
        });
    std::lock_guard<std::mutex> lock(mutex_);
    pose_writer_ = &p.createWriter(p.topic<PoseType>(t.pose), onDemand(dds::poseWriterQos()));
    status_writer_ = &p.createWriter(p.topic<lanegeo_msgs::msg::LocalizationStatusPubSubType>(t.status),
                                     onDemand(dds::statusWriterQos()));
    if (config.frames.publish != TfPublish::Off) {
      topics_.push_back(t.tf);
      tf_writer_ = &p.createWriter(p.topic<tf2_msgs::msg::TFMessagePubSubType>(t.tf), onDemand(dds::tfWriterQos()));
    }
    if (config.markers.enabled) {
      topics_.push_back(t.markers);
      markers_writer_ = &p.createWriter(p.topic<visualization_msgs::msg::MarkerArrayPubSubType>(t.markers),
                                        onDemand(dds::markersWriterQos()));
    }
    odometry_reader_ = &p.createReader(p.topic<nav_msgs::msg::OdometryPubSubType>(t.odometry),
                                       onDemand(dds::odometryReaderQos(input)), odometry_listener_.get());
    markings_reader_ = &p.createReader(p.topic<lanegeo_msgs::msg::LaneMarkingArrayPubSubType>(t.lane_markings),
                                       onDemand(dds::laneMarkingsReaderQos(input)), markings_listener_.get());
    initial_pose_reader_ = &p.createReader(p.topic<PoseType>(t.initialpose), onDemand(dds::initialPoseReaderQos()),
                                           initial_pose_listener_.get());
  }
  ~VehicleNode() override {
    std::lock_guard<std::mutex> lock(mutex_);
    p_.deleteReader(*initial_pose_reader_);
    p_.deleteReader(*markings_reader_);
    p_.deleteReader(*odometry_reader_);
    if (markers_writer_ != nullptr) p_.deleteWriter(*markers_writer_);
    if (tf_writer_ != nullptr) p_.deleteWriter(*tf_writer_);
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
  void publishTransform(const TransformReport& t) override {
    if (tf_writer_ == nullptr) return;
    auto msg = dds::toTfMsg(t.stamp, t.parent, t.child, t.transform);
    tf_writer_->write(&msg);
  }
  void publishMarkers(const MarkerReport& m) override {
    if (markers_writer_ == nullptr) return;
    auto msg = toMarkerArrayMsg(m);
    markers_writer_->write(&msg);
  }

 private:
  dds::Participant& p_;
  std::mutex& mutex_;
  std::string frame_id_;
  std::vector<std::string> topics_;
  std::unique_ptr<fdds::DataReaderListener> odometry_listener_, markings_listener_, initial_pose_listener_;
  fdds::DataWriter* pose_writer_ = nullptr;
  fdds::DataWriter* status_writer_ = nullptr;
  fdds::DataWriter* tf_writer_ = nullptr;
  fdds::DataWriter* markers_writer_ = nullptr;
  fdds::DataReader* odometry_reader_ = nullptr;
  fdds::DataReader* markings_reader_ = nullptr;
  fdds::DataReader* initial_pose_reader_ = nullptr;
};

class FleetNode : public FleetEdge {
 public:
  FleetNode(const ServiceConfig& config, FleetCallbacks cb)
      : config_(config), discovery_(config_, std::move(cb.on_vehicle_seen)) {
    checkFleetTopics(config);
    const std::string ns = dds::normaliseNamespace(config.ns);
    dds::ParticipantOptions options;
    options.profile_file = config.dds_profile;
    options.domain_id = config.domain_id;
    options.name = "lanegeo_fleet" + ns;
    options.adjust_qos = enlargeReceiveBuffers;
    participant_ = std::make_unique<dds::Participant>(options, &discovery_, fdds::StatusMask::none());
    auto& p = *participant_;
    shards_ = std::make_unique<ShardChannel>(p, mutex_, config, cb);
    const TopicNames t = resolveTopics(config, ns);
    std::lock_guard<std::mutex> lock(mutex_);
    diagnostics_writer_ = &p.createWriter(p.topic<diagnostic_msgs::msg::DiagnosticArrayPubSubType>(t.diagnostics),
                                          dds::diagnosticsWriterQos());
    reply_writer_ = &p.createWriter(p.topic<lanegeo_msgs::srv::LoadMap_ResponsePubSubType>(t.load_map_reply),
                                    dds::serviceWriterQos(), &reply_listener_);
    request_listener_ = makeListener<lanegeo_msgs::srv::LoadMap_Request>(
        [f = cb.on_map_request](const lanegeo_msgs::srv::LoadMap_Request& m, const fdds::SampleInfo& info) {
        f(fromRequestMsg(m), replyAddressOf(info));
        });
    p.createReader(p.topic<lanegeo_msgs::srv::LoadMap_RequestPubSubType>(t.load_map_request),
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
  void publishFleetStatus(const ShardStatusReport& status) override { shards_->publish(status); }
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

std::unique_ptr<FleetEdge> makeDdsFleetEdge(const ServiceConfig& config, FleetCallbacks callbacks) {
  return std::make_unique<FleetNode>(config, std::move(callbacks));
}

}  // namespace lanegeo::service
