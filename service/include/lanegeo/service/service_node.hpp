// The service's DDS participant: input readers whose listeners only copy samples out,
// the output writers, and the load_map request-reply endpoints (rmw_fastrtps style).
#pragma once

#include <fastdds/rtps/common/SampleIdentity.h>

#include <chrono>
#include <functional>
#include <memory>

#include "diagnostic_msgs/msg/DiagnosticArray.h"
#include "lanegeo/core/estimate.hpp"
#include "lanegeo/io/detection_frame.hpp"
#include "lanegeo/service/map_store.hpp"
#include "lanegeo/service/service_config.hpp"
#include "lanegeo_msgs/msg/LocalizationStatus.h"
#include "lanegeo_msgs/srv/LoadMap.h"

namespace lanegeo::service {

/// Identifies a load_map request for its reply: the client's reply-reader GUID and the
/// request's sequence number.
using RequestId = eprosima::fastrtps::rtps::SampleIdentity;

struct NodeCallbacks {
  // Called on Fast DDS's listener threads: must only copy and return.
  std::function<void(const core::StampedPose&)> on_odometry;
  std::function<void(io::DetectionFrame&&)> on_detections;
  std::function<void(const MapRequest&, const RequestId&)> on_map_request;
};

class ServiceNode {
 public:
  /// Creates every DDS entity; throws dds::DdsError naming the one that failed.
  ServiceNode(const ServiceConfig& config, NodeCallbacks callbacks);
  ~ServiceNode();
  ServiceNode(const ServiceNode&) = delete;
  ServiceNode& operator=(const ServiceNode&) = delete;

  void publishPose(const core::Estimate& estimate);
  void publishStatus(lanegeo_msgs::msg::LocalizationStatus& status);
  void publishDiagnostics(diagnostic_msgs::msg::DiagnosticArray& diagnostics);
  /// Waits (at most `wait`) until the client's reply reader is matched, then replies.
  /// Returns false when it never matched (the reply is still written).
  bool sendReply(const RequestId& request, lanegeo_msgs::srv::LoadMap_Response& response,
                 std::chrono::milliseconds wait);
  /// The DDS profile file in use.
  const std::string& profilePath() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lanegeo::service
