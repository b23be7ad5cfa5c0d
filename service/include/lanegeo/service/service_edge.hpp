// The service's edge to the outside: what the real-time loop receives (callbacks) and
// publishes, in core and service types only. ServiceNode is the DDS implementation; tests
// drive the loop through a fake edge, without a network.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "lanegeo/core/detection_frame.hpp"
#include "lanegeo/core/estimate.hpp"
#include "lanegeo/service/map_store.hpp"
#include "lanegeo/service/markers.hpp"
#include "lanegeo/service/status_report.hpp"

namespace lanegeo::service {

/// Identifies a load_map request for its reply: the client's reply-reader GUID (16 bytes:
/// prefix, entity id) and the request's sequence number. Opaque to the loop.
struct RequestId {
  std::array<std::uint8_t, 16> client_guid{};
  std::uint64_t sequence = 0;
};

/// The load_map reply (lanegeo_msgs/srv/LoadMap response).
struct MapReply {
  MapLoadResult result = MapLoadResult::UndefinedFailure;
  std::string message;
  std::uint32_t markings = 0;
  double length_m = 0.0;
};

/// A pose to start from (ROS 2 `initialpose`, geometry_msgs/PoseWithCovarianceStamped).
struct InitialPoseRequest {
  double stamp = 0.0;  // s; 0 (or not covered by the odometry): "now", the next frame's instant
  std::string frame_id;
  core::Pose2 pose;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  // (x, y, yaw), m² / rad²
};

/// One transform on /tf: `parent` -> `child` at `stamp` (planar; z and roll, pitch 0).
struct TransformReport {
  double stamp = 0.0;  // s, the detection stamp
  std::string parent;
  std::string child;
  core::Pose2 transform;  // the child's pose in the parent frame
};

struct EdgeCallbacks {
  // Called on the edge's receive threads: must only copy and return.
  std::function<void(const core::StampedPose&)> on_odometry;
  std::function<void(core::DetectionFrame&&)> on_detections;
  std::function<void(const MapRequest&, const RequestId&)> on_map_request;
  std::function<void(const InitialPoseRequest&)> on_initial_pose;
  /// Input samples the edge knows were lost in transit (gaps in a best-effort writer's
  /// sequence numbers), as they are detected; may be empty.
  std::function<void(std::uint64_t)> on_odometry_lost;
  std::function<void(std::uint64_t)> on_detections_lost;
};

/// What one vehicle's session publishes: its poses, statuses, transforms (/tf) and, when
/// markers.enabled, its RViz markers (lanegeo/markers).
class SessionOutput {
 public:
  virtual ~SessionOutput() = default;
  virtual void publishPose(const core::Estimate& estimate) = 0;
  virtual void publishStatus(const StatusReport& status) = 0;
  virtual void publishTransform(const TransformReport& transform) = 0;
  virtual void publishMarkers(const MarkerReport& markers) = 0;
};

class ServiceEdge : public SessionOutput {
 public:
  virtual void publishDiagnostics(const DiagnosticsReport& diagnostics) = 0;
  /// Waits (at most `wait`) until the client can receive the reply, then replies.
  /// Returns false when it never could (the reply is still sent).
  virtual bool sendReply(const RequestId& request, const MapReply& reply,
                         std::chrono::milliseconds wait) = 0;
  /// Where the edge's transport comes from (the DDS profile file), for the start-up log.
  virtual std::string describe() const = 0;
};

struct ServiceConfig;
/// Creates the edge of a service; the callbacks stay valid until the edge is destroyed.
using EdgeFactory = std::function<std::unique_ptr<ServiceEdge>(const ServiceConfig&, EdgeCallbacks)>;

}  // namespace lanegeo::service
