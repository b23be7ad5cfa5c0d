// What every DDS client command shares: the --namespace/--domain/--dds-profile/--remap
// options, the participant they give, and the topic names of the service under that
// namespace with those remap rules (the service's own rules, as lanegeo-service --remap).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lanegeo/core/se2.hpp"
#include "lanegeo/dds/participant.hpp"
#include "lanegeo/io/tum.hpp"
#include "nav_msgs/msg/Odometry.h"

namespace lanegeo::cli {

struct DdsClientOptions {
  std::string ros_namespace;   // ROS 2 namespace of the service ("" = none)
  std::uint32_t domain_id = 0; // DDS domain (ROS_DOMAIN_ID)
  std::string profile_file;    // Fast DDS XML profile; empty = the loopback profile
  std::vector<std::string> remaps;  // --remap FROM:=TO: the service's rules (node lanegeo_service)
  dds::WireFaults wire_faults;      // fault injection (replay --drop-percent); none by default
};

/// Registers --namespace, --domain, --dds-profile and --remap (-r) on `cmd`.
void addDdsClientOptions(CLI::App& cmd, DdsClientOptions& options);

/// A participant named `name` from the options (throws dds::DdsError).
std::unique_ptr<dds::Participant> makeClientParticipant(const DdsClientOptions& options,
                                                        const std::string& name);

/// The fully qualified ROS 2 name of the service's `name` (a default name, e.g.
/// dds::names::kStatus) as the service resolves it with the options' namespace and remap
/// rules (`__ns:=` and `__node:=` rules included; the node is lanegeo_service by default).
/// Throws std::invalid_argument for a malformed namespace or rule.
std::string serviceName(const DdsClientOptions& options, const std::string& name);
/// Its DDS topic ("rt" + the name).
std::string serviceTopic(const DdsClientOptions& options, const std::string& name);

/// nav_msgs/Odometry of a planar prior pose: header (stamp, frame "map"), child frame
/// "base_link", pose.pose from (x, y, yaw); twist and covariances zero.
nav_msgs::msg::Odometry toOdometryMsg(const core::StampedPose& pose);
/// The same for a TUM record, its position and quaternion sent unchanged (no yaw round
/// trip), so the service converts exactly what `lanegeo run` reads from the file.
nav_msgs::msg::Odometry toOdometryMsg(const io::TumRecord& record);

/// Nanoseconds since the epoch of a message stamp: the key that pairs a detection frame
/// with the pose and status the service publishes for it (same stamp, to the nanosecond).
std::int64_t stampKey(const builtin_interfaces::msg::Time& t);
/// The same key of a stamp in seconds, through the conversion the sender uses.
std::int64_t stampKey(double stamp_s);

}  // namespace lanegeo::cli
