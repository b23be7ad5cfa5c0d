// The edge between DDS samples and lanegeo's own types. No maths beyond unit conversion.
#pragma once

#include <Eigen/Core>
#include <string>

#include "builtin_interfaces/msg/Time.h"
#include "geometry_msgs/msg/PoseWithCovarianceStamped.h"
#include "geometry_msgs/msg/Quaternion.h"
#include "lanegeo/core/se2.hpp"
#include "lanegeo/core/detection_frame.hpp"
#include "lanegeo_msgs/msg/LaneMarkingArray.h"
#include "nav_msgs/msg/Odometry.h"
#include "tf2_msgs/msg/TFMessage.h"

namespace lanegeo::dds {

/// Seconds (double) to builtin_interfaces/Time: sec = floor(t), nanosec in [0, 1e9), rounded
/// to the nearest nanosecond. Throws std::invalid_argument when t is not finite or does not
/// fit the int32 seconds of the message.
builtin_interfaces::msg::Time toTimeMsg(double stamp_s);
double fromTimeMsg(const builtin_interfaces::msg::Time& t);

/// Planar orientation: rotation by yaw about z.
geometry_msgs::msg::Quaternion yawToQuaternion(double yaw_rad);
/// Yaw of a quaternion (its rotation projected on the plane), atan2-based so the sign is
/// kept; the quaternion need not be normalised.
double quaternionToYaw(const geometry_msgs::msg::Quaternion& q);

lanegeo_msgs::msg::LaneMarkingArray toMsg(const core::DetectionFrame& frame);
/// Copies the markings as they are (validation is the receiver's business); z is dropped.
core::DetectionFrame fromMsg(const lanegeo_msgs::msg::LaneMarkingArray& msg);

/// A planar pose with its 3x3 covariance over (x, y, yaw) as a ROS pose message: the 6x6
/// covariance is row-major over (x, y, z, rot x, rot y, rot z); only the x, y, yaw rows and
/// columns are filled (indices 0, 1, 5), the others are 0 (planar estimate).
geometry_msgs::msg::PoseWithCovarianceStamped toPoseMsg(const core::StampedPose& pose,
                                                        const Eigen::Matrix3d& covariance,
                                                        const std::string& frame_id);
/// The planar pose of a pose message and its (x, y, yaw) covariance block.
core::StampedPose fromPoseMsg(const geometry_msgs::msg::PoseWithCovarianceStamped& msg,
                              Eigen::Matrix3d* covariance = nullptr);

/// A /tf sample of one planar transform `parent` -> `child` (the child's pose in the parent
/// frame: translation (x, y, 0), rotation by yaw about z).
tf2_msgs::msg::TFMessage toTfMsg(double stamp_s, const std::string& parent, const std::string& child,
                                 const core::Pose2& transform);

/// The planar pose of an odometry message (header stamp, pose.pose).
core::StampedPose fromOdometryMsg(const nav_msgs::msg::Odometry& msg);

}  // namespace lanegeo::dds
