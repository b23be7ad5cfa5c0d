// The service's DDS interface: ROS 2 names mapped to DDS topics as rmw_fastrtps does, and
// the QoS of every reader and writer (service side and client side), in one place.
//
//   name                 type                                       service  QoS
//   odometry             nav_msgs/msg/Odometry                      in       BEST_EFFORT, KEEP_LAST 50
//   lane_markings        lanegeo_msgs/msg/LaneMarkingArray          in       BEST_EFFORT, KEEP_LAST 5
//   georeferenced_pose   geometry_msgs/msg/PoseWithCovarianceStamped out     RELIABLE, KEEP_LAST 10, VOLATILE
//   lanegeo/status       lanegeo_msgs/msg/LocalizationStatus        out      BEST_EFFORT, KEEP_LAST 5
//   /diagnostics         diagnostic_msgs/msg/DiagnosticArray        out      RELIABLE, KEEP_LAST 10
//   load_map (service)   lanegeo_msgs/srv/LoadMap                   server   RELIABLE, KEEP_LAST 10, VOLATILE
//   /tf                  tf2_msgs/msg/TFMessage                     out      RELIABLE, KEEP_LAST 100, VOLATILE
//   initialpose          geometry_msgs/msg/PoseWithCovarianceStamped in      RELIABLE, KEEP_LAST 10, VOLATILE
//   lanegeo/markers      visualization_msgs/msg/MarkerArray, <= 2 Hz out     RELIABLE, KEEP_LAST 5, VOLATILE
//
// /tf has tf2_ros's TransformBroadcaster QoS (DynamicBroadcasterQoS: reliable, volatile,
// depth 100); initialpose is read as AMCL reads it (system default QoS: reliable, depth 10),
// matching RViz's "2D Pose Estimate" (reliable). lanegeo/markers (off by default) is reliable, so
// RViz's marker display (reliable or best effort) and Foxglove match it. The names are the defaults: the service
// resolves service.topics.* and --remap (lanegeo/service/topic_names.hpp).
//
// A best-effort reader matches both reliable and best-effort writers, so the inputs accept
// ROS 2 sensor-data publishers and default (reliable) publishers alike.
#pragma once

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <string>

namespace lanegeo::dds {

namespace names {
inline constexpr const char* kOdometry = "odometry";
inline constexpr const char* kLaneMarkings = "lane_markings";
inline constexpr const char* kPose = "georeferenced_pose";
inline constexpr const char* kStatus = "lanegeo/status";
inline constexpr const char* kDiagnostics = "/diagnostics";
inline constexpr const char* kLoadMap = "load_map";
inline constexpr const char* kTf = "/tf";
inline constexpr const char* kInitialPose = "initialpose";
inline constexpr const char* kMarkers = "lanegeo/markers";
}  // namespace names

/// Checks a ROS 2 namespace ("", "/", "car7", "/fleet/car7"): tokens of [A-Za-z0-9_],
/// not starting with a digit, separated by single '/'. Returns it normalised to "" or
/// "/a/b" (leading slash, no trailing slash); throws std::invalid_argument naming it.
std::string normaliseNamespace(const std::string& ns);

/// DDS topic of a ROS 2 topic name: "rt" + namespace + "/" + name; an absolute name
/// ("/diagnostics") ignores the namespace. `ns` as returned by normaliseNamespace().
std::string topicName(const std::string& ns, const std::string& name);
/// DDS topics of a ROS 2 service: "rq<ns>/<name>Request" and "rr<ns>/<name>Reply".
std::string requestTopicName(const std::string& ns, const std::string& service);
std::string replyTopicName(const std::string& ns, const std::string& service);

enum class Reliability { BestEffort, Reliable };

/// QoS of a reader: reliability, KEEP_LAST depth, VOLATILE, with the realloc memory
/// policy rmw_fastrtps uses (samples of unbounded sequences of any size).
eprosima::fastdds::dds::DataReaderQos readerQos(Reliability reliability, int depth);
/// How a writer sends: Synchronous in the writing thread (no hand-over to Fast DDS's
/// asynchronous thread: lower latency, rmw_fastrtps' default since ROS 2 Humble), for
/// samples of a bounded, small size; Asynchronous for samples that may be large (write()
/// does not wait on the socket).
enum class PublishMode { Synchronous, Asynchronous };
/// The same for a writer.
eprosima::fastdds::dds::DataWriterQos writerQos(Reliability reliability, int depth,
                                                 PublishMode mode = PublishMode::Asynchronous);

// The service side of the table above.
inline eprosima::fastdds::dds::DataReaderQos odometryReaderQos(Reliability r = Reliability::BestEffort) {
  return readerQos(r, 50);
}
inline eprosima::fastdds::dds::DataReaderQos laneMarkingsReaderQos(Reliability r = Reliability::BestEffort) {
  return readerQos(r, 5);
}
// The pose, its status and tf are small (a pose with its covariance, a few strings):
// sent synchronously, from the worker that computed them.
inline eprosima::fastdds::dds::DataWriterQos poseWriterQos() {
  return writerQos(Reliability::Reliable, 10, PublishMode::Synchronous);
}
inline eprosima::fastdds::dds::DataWriterQos statusWriterQos() {
  return writerQos(Reliability::BestEffort, 5, PublishMode::Synchronous);
}
inline eprosima::fastdds::dds::DataWriterQos diagnosticsWriterQos() { return writerQos(Reliability::Reliable, 10); }
inline eprosima::fastdds::dds::DataWriterQos tfWriterQos() {
  return writerQos(Reliability::Reliable, 100, PublishMode::Synchronous);
}
inline eprosima::fastdds::dds::DataReaderQos tfReaderQos() { return readerQos(Reliability::Reliable, 100); }
inline eprosima::fastdds::dds::DataWriterQos markersWriterQos() { return writerQos(Reliability::Reliable, 5); }
inline eprosima::fastdds::dds::DataReaderQos markersReaderQos() { return readerQos(Reliability::Reliable, 5); }
inline eprosima::fastdds::dds::DataReaderQos initialPoseReaderQos() { return readerQos(Reliability::Reliable, 10); }
inline eprosima::fastdds::dds::DataReaderQos serviceReaderQos() { return readerQos(Reliability::Reliable, 10); }
inline eprosima::fastdds::dds::DataWriterQos serviceWriterQos() { return writerQos(Reliability::Reliable, 10); }

}  // namespace lanegeo::dds
