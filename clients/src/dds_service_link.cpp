#include "dds_service_link.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <thread>

#include "geometry_msgs/msg/PoseWithCovarianceStampedPubSubTypes.h"
#include "lanegeo/dds/convert.hpp"
#include "lanegeo/dds/wait.hpp"
#include "lanegeo_msgs/msg/LaneMarkingArrayPubSubTypes.h"
#include "lanegeo_msgs/msg/LocalizationStatusPubSubTypes.h"
#include "nav_msgs/msg/OdometryPubSubTypes.h"

namespace lanegeo::cli {

namespace {
// After our endpoints matched, the service's endpoints may need a moment to match ours
// (discovery is per side); best-effort samples sent before that are lost.
constexpr std::chrono::milliseconds kSettle{300};
}  // namespace

ServiceLink::ServiceLink(const DdsClientOptions& o, dds::Reliability input_reliability,
                         const std::string& participant_name)
    : participant_(makeClientParticipant(o, participant_name)), p_(participant_.get()) {
  createEndpoints(o, input_reliability);
}

ServiceLink::ServiceLink(dds::Participant& shared, const DdsClientOptions& o, dds::Reliability input_reliability)
    : p_(&shared) {
  createEndpoints(o, input_reliability);
}

ServiceLink::~ServiceLink() {
  if (participant_) return;  // the participant's teardown deletes everything
  p_->deleteReader(*status_reader_);
  p_->deleteReader(*pose_reader_);
  p_->deleteWriter(*markings_writer_);
  p_->deleteWriter(*odometry_writer_);
}

void ServiceLink::createEndpoints(const DdsClientOptions& o, dds::Reliability input_reliability) {
  auto& p = *p_;
  // Synchronous, as a ROS 2 publisher sends since Humble: the sample leaves from the
  // caller's thread, without a hand-over to Fast DDS's asynchronous writer thread.
  odometry_writer_ = &p.createWriter(
      p.topic<nav_msgs::msg::OdometryPubSubType>(serviceTopic(o, dds::names::kOdometry)),
      dds::writerQos(input_reliability, 50, dds::PublishMode::Synchronous));
  markings_writer_ = &p.createWriter(
      p.topic<lanegeo_msgs::msg::LaneMarkingArrayPubSubType>(
          serviceTopic(o, dds::names::kLaneMarkings)),
      dds::writerQos(input_reliability, 5, dds::PublishMode::Synchronous));
  pose_reader_ = &p.createReader(
      p.topic<geometry_msgs::msg::PoseWithCovarianceStampedPubSubType>(
          serviceTopic(o, dds::names::kPose)),
      dds::readerQos(dds::Reliability::Reliable, 10), &poses_);
  status_reader_ = &p.createReader(p.topic<lanegeo_msgs::msg::LocalizationStatusPubSubType>(
                                       serviceTopic(o, dds::names::kStatus)),
                                   dds::readerQos(dds::Reliability::BestEffort, 5), &status_);
}

void ServiceLink::waitForService(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  auto left = [&deadline] {
    return std::chrono::duration_cast<std::chrono::milliseconds>(
        std::max(deadline - std::chrono::steady_clock::now(), std::chrono::steady_clock::duration(0)));
  };
  std::string missing;
  if (!dds::waitForMatch(*odometry_writer_, 1, left())) missing += " odometry";
  if (!dds::waitForMatch(*markings_writer_, 1, left())) missing += " lane_markings";
  if (!dds::waitForMatch(*pose_reader_, 1, left())) missing += " georeferenced_pose";
  if (!missing.empty()) {
    throw std::runtime_error("no lanegeo-service matched within " +
                             std::to_string(timeout.count()) + " ms (topics:" + missing +
                             "); is it running on this domain and namespace?");
  }
  std::this_thread::sleep_for(kSettle);
}

bool ServiceLink::publishOdometry(const core::StampedPose& pose) {
  return publishOdometry(io::tumRecordOf(pose));
}

bool ServiceLink::publishOdometry(const io::TumRecord& record) {
  nav_msgs::msg::Odometry msg = toOdometryMsg(record);
  return odometry_writer_->write(&msg);
}

bool ServiceLink::publishFrame(const io::DetectionFrame& frame) {
  lanegeo_msgs::msg::LaneMarkingArray msg = dds::toMsg(frame);
  return markings_writer_->write(&msg);
}

std::vector<core::StampedPose> receivedTrajectory(const SampleInbox<PoseMsg>& inbox) {
  std::map<std::int64_t, core::StampedPose> by_stamp;
  for (const auto& e : inbox.entries()) by_stamp.emplace(e.stamp_key, dds::fromPoseMsg(e.msg));
  std::vector<core::StampedPose> out;
  out.reserve(by_stamp.size());
  for (const auto& [key, pose] : by_stamp) out.push_back(pose);
  return out;
}

}  // namespace lanegeo::cli
