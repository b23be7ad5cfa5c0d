#include "lanegeo/service/service_node.hpp"

#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/rtps/common/WriteParams.h>

#include <condition_variable>
#include <mutex>
#include <set>
#include <thread>

#include "diagnostic_msgs/msg/DiagnosticArrayPubSubTypes.h"
#include "geometry_msgs/msg/PoseWithCovarianceStampedPubSubTypes.h"
#include "lanegeo/dds/convert.hpp"
#include "lanegeo/dds/participant.hpp"
#include "lanegeo/dds/topics.hpp"
#include "lanegeo_msgs/msg/LaneMarkingArrayPubSubTypes.h"
#include "lanegeo_msgs/msg/LocalizationStatusPubSubTypes.h"
#include "lanegeo_msgs/srv/LoadMapPubSubTypes.h"
#include "nav_msgs/msg/OdometryPubSubTypes.h"

namespace lanegeo::service {

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

// A listener drains at most this many samples per callback, so it always returns soon.
constexpr int kMaxTakesPerCallback = 256;

/// Takes every available sample of type Msg and hands it to `handle`.
template <class Msg, class Handle>
class TakingListener : public fdds::DataReaderListener {
 public:
  explicit TakingListener(Handle handle) : handle_(std::move(handle)) {}
  void on_data_available(fdds::DataReader* reader) override {
    fdds::SampleInfo info;
    for (int i = 0; i < kMaxTakesPerCallback; ++i) {
      if (reader->take_next_sample(&msg_, &info) != ReturnCode_t::RETCODE_OK) return;
      if (info.valid_data) handle_(msg_, info);
    }
  }

 private:
  Handle handle_;
  Msg msg_;  // reused buffer: only this listener's thread touches it
};

template <class Msg, class Handle>
std::unique_ptr<fdds::DataReaderListener> makeListener(Handle h) {
  return std::make_unique<TakingListener<Msg, Handle>>(std::move(h));
}

/// Tracks which readers the reply writer is matched with (DataWriter::
/// get_matched_subscriptions is not supported by Fast DDS 2.9).
class ReplyMatchListener : public fdds::DataWriterListener {
 public:
  void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& s) override {
    const rtps::GUID_t guid = rtps::iHandle2GUID(s.last_subscription_handle);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (s.current_count_change > 0) matched_.insert(guid); else matched_.erase(guid);
    }
    cv_.notify_all();
  }
  bool waitFor(const rtps::GUID_t& guid, std::chrono::milliseconds wait) {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_for(lock, wait, [&] { return matched_.count(guid) > 0; });
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::set<rtps::GUID_t> matched_;
};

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

ServiceNode::ServiceNode(const ServiceConfig& config, NodeCallbacks cb) : impl_(new Impl) {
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
        // rmw_fastrtps: the client puts its reply reader's GUID in related_sample_identity;
        // the reply goes to {that GUID, this request's sequence number}.
        RequestId id = info.sample_identity;
        if (info.related_sample_identity.writer_guid() != rtps::GUID_t::unknown()) {
          id.writer_guid(info.related_sample_identity.writer_guid());
        }
        f(MapRequest{m.map_url(), m.format(), m.origin_lat(), m.origin_lon()}, id);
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

void ServiceNode::publishStatus(lanegeo_msgs::msg::LocalizationStatus& status) {
  impl_->status_writer->write(&status);
}

void ServiceNode::publishDiagnostics(diagnostic_msgs::msg::DiagnosticArray& diagnostics) {
  impl_->diagnostics_writer->write(&diagnostics);
}

bool ServiceNode::sendReply(const RequestId& request, lanegeo_msgs::srv::LoadMap_Response& response,
                            std::chrono::milliseconds wait) {
  const bool matched = impl_->reply_listener.waitFor(request.writer_guid(), wait);
  rtps::WriteParams params;
  params.related_sample_identity(request);
  impl_->reply_writer->write(&response, params);
  return matched;
}

const std::string& ServiceNode::profilePath() const { return impl_->participant->profilePath(); }

}  // namespace lanegeo::service
