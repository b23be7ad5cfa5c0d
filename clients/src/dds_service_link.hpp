// A client's DDS view of a running lanegeo-service: writers on its input topics, readers on
// its outputs (QoS from lanegeo/dds/topics.hpp), each reader filling a SampleInbox.
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "dds_client.hpp"
#include "dds_inbox.hpp"
#include "diagnostic_msgs/msg/DiagnosticArray.h"
#include "geometry_msgs/msg/PoseWithCovarianceStamped.h"
#include "lanegeo/dds/topics.hpp"
#include "lanegeo/io/detection_frame.hpp"
#include "lanegeo_msgs/msg/LocalizationStatus.h"

namespace lanegeo::cli {

using PoseMsg = geometry_msgs::msg::PoseWithCovarianceStamped;
using StatusMsg = lanegeo_msgs::msg::LocalizationStatus;
using DiagnosticsMsg = diagnostic_msgs::msg::DiagnosticArray;

class ServiceLink {
 public:
  /// Inputs published with `input_reliability` (depths as the service's readers: 50, 5).
  ServiceLink(const DdsClientOptions& options, dds::Reliability input_reliability,
              const std::string& participant_name);
  /// The same endpoints on `shared`, a participant of many links (lanegeo fleet-sim: one
  /// per process, a link per vehicle namespace); it must outlive the link. Not thread-safe
  /// against other entity creation on `shared`.
  ServiceLink(dds::Participant& shared, const DdsClientOptions& options, dds::Reliability input_reliability);
  /// With a shared participant, deletes this link's endpoints (its inboxes go with it).
  ~ServiceLink();
  ServiceLink(const ServiceLink&) = delete;
  ServiceLink& operator=(const ServiceLink&) = delete;

  /// Waits until both input writers and the pose reader have matched the service (at
  /// most `timeout`), then a short settle so the service's side has matched us too.
  /// Throws std::runtime_error naming the endpoints that did not match.
  void waitForService(std::chrono::milliseconds timeout);

  /// false when the write failed (DDS error); the sample is then not sent.
  bool publishOdometry(const core::StampedPose& pose);
  bool publishOdometry(const io::TumRecord& record);  // position and quaternion unchanged
  bool publishFrame(const io::DetectionFrame& frame);

  SampleInbox<PoseMsg>& poses() { return poses_; }
  SampleInbox<StatusMsg>& status() { return status_; }

 private:
  // Inboxes before the participant: they must outlive the readers that call them.
  SampleInbox<PoseMsg> poses_;
  SampleInbox<StatusMsg> status_;
  void createEndpoints(const DdsClientOptions& options, dds::Reliability input_reliability);

  std::unique_ptr<dds::Participant> participant_;  // own; null with a shared one
  dds::Participant* p_ = nullptr;                  // the one used
  eprosima::fastdds::dds::DataReader* status_reader_ = nullptr;
  eprosima::fastdds::dds::DataWriter* odometry_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* markings_writer_ = nullptr;
  eprosima::fastdds::dds::DataReader* pose_reader_ = nullptr;
};

/// The poses received, one per stamp (the first), in stamp order.
std::vector<core::StampedPose> receivedTrajectory(const SampleInbox<PoseMsg>& inbox);

}  // namespace lanegeo::cli
