#include "lanegeo/dds/convert.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "lanegeo/core/quaternion_yaw.hpp"

namespace lanegeo::dds {

namespace {

// Covariance indices of x, y and yaw (rot z) in the row-major 6x6 ROS covariance.
constexpr int kRosIndex[3] = {0, 1, 5};

core::Pose2 planarPose(const geometry_msgs::msg::Pose& p) {
  return {p.position().x(), p.position().y(), quaternionToYaw(p.orientation())};
}

}  // namespace

builtin_interfaces::msg::Time toTimeMsg(double stamp_s) {
  if (!std::isfinite(stamp_s) || stamp_s < std::numeric_limits<std::int32_t>::min() ||
      stamp_s >= static_cast<double>(std::numeric_limits<std::int32_t>::max()) + 1.0) {
    throw std::invalid_argument("stamp " + std::to_string(stamp_s) +
                                " s does not fit builtin_interfaces/Time");
  }
  double sec = std::floor(stamp_s);
  auto nsec = static_cast<std::int64_t>(std::llround((stamp_s - sec) * 1e9));
  if (nsec >= 1000000000) {  // rounding carried into the next second
    sec += 1.0;
    nsec -= 1000000000;
  }
  builtin_interfaces::msg::Time t;
  t.sec(static_cast<std::int32_t>(sec));
  t.nanosec(static_cast<std::uint32_t>(nsec));
  return t;
}

double fromTimeMsg(const builtin_interfaces::msg::Time& t) {
  // The double nearest to sec + nanosec / 1e9, correctly rounded: written as decimal text
  // and parsed, the way the dataset readers parse a stamp. A stamp read from text with up to
  // 9 decimals ("12.300000000") so comes back as the very double `lanegeo run` reads; plain
  // floating-point arithmetic is off by one ulp for some stamps.
  // nanosec >= 1e9 (not normalised by the sender) carries into the seconds.
  std::int64_t sec = static_cast<std::int64_t>(t.sec()) + t.nanosec() / 1000000000U;
  std::int64_t nsec = t.nanosec() % 1000000000U;
  const bool negative = sec < 0;
  if (negative && nsec > 0) {  // -2 s + 0.5 s = -(1 s + 0.5 s)
    sec += 1;
    nsec = 1000000000 - nsec;
  }
  char text[40];
  const int n = std::snprintf(text, sizeof text, "%s%lld.%09lld", negative ? "-" : "",
                              static_cast<long long>(negative ? -sec : sec),
                              static_cast<long long>(nsec));
  double value = 0.0;
  std::from_chars(text, text + n, value);
  return value;
}

geometry_msgs::msg::Quaternion yawToQuaternion(double yaw_rad) {
  geometry_msgs::msg::Quaternion q;
  q.x(0.0);
  q.y(0.0);
  q.z(std::sin(0.5 * yaw_rad));
  q.w(std::cos(0.5 * yaw_rad));
  return q;
}

double quaternionToYaw(const geometry_msgs::msg::Quaternion& q) {
  // The TUM reader's conversion, so an offline run and the service agree to the bit.
  return core::yawFromQuaternion(q.x(), q.y(), q.z(), q.w());
}

lanegeo_msgs::msg::LaneMarkingArray toMsg(const core::DetectionFrame& frame) {
  lanegeo_msgs::msg::LaneMarkingArray msg;
  msg.header().stamp(toTimeMsg(frame.stamp));
  msg.header().frame_id(frame.frame_id);
  msg.markings().reserve(frame.markings.size());
  for (const auto& m : frame.markings) {
    lanegeo_msgs::msg::LaneMarking out;
    out.type(static_cast<std::uint8_t>(m.type));
    out.confidence(m.confidence);
    out.points().reserve(m.points.size());
    for (const auto& p : m.points) {
      geometry_msgs::msg::Point point;
      point.x(p.x());
      point.y(p.y());
      point.z(0.0);
      out.points().push_back(point);
    }
    msg.markings().push_back(std::move(out));
  }
  return msg;
}

core::DetectionFrame fromMsg(const lanegeo_msgs::msg::LaneMarkingArray& msg) {
  core::DetectionFrame frame;
  frame.stamp = fromTimeMsg(msg.header().stamp());
  frame.frame_id = msg.header().frame_id();
  frame.markings.reserve(msg.markings().size());
  for (const auto& m : msg.markings()) {
    core::DetectedMarking out;
    out.type = m.type() <= 2 ? static_cast<core::MarkingType>(m.type()) : core::MarkingType::Unknown;
    out.confidence = m.confidence();
    out.points.reserve(m.points().size());
    for (const auto& p : m.points()) out.points.emplace_back(p.x(), p.y());
    frame.markings.push_back(std::move(out));
  }
  return frame;
}

geometry_msgs::msg::PoseWithCovarianceStamped toPoseMsg(const core::StampedPose& pose,
                                                        const Eigen::Matrix3d& covariance,
                                                        const std::string& frame_id) {
  geometry_msgs::msg::PoseWithCovarianceStamped msg;
  msg.header().stamp(toTimeMsg(pose.stamp));
  msg.header().frame_id(frame_id);
  auto& p = msg.pose().pose();
  p.position().x(pose.pose.x);
  p.position().y(pose.pose.y);
  p.position().z(0.0);
  p.orientation(yawToQuaternion(pose.pose.yaw));
  std::array<double, 36> cov{};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      cov[static_cast<std::size_t>(kRosIndex[r] * 6 + kRosIndex[c])] = covariance(r, c);
    }
  }
  msg.pose().covariance(cov);
  return msg;
}

core::StampedPose fromPoseMsg(const geometry_msgs::msg::PoseWithCovarianceStamped& msg,
                              Eigen::Matrix3d* covariance) {
  if (covariance != nullptr) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        (*covariance)(r, c) =
            msg.pose().covariance()[static_cast<std::size_t>(kRosIndex[r] * 6 + kRosIndex[c])];
      }
    }
  }
  return {fromTimeMsg(msg.header().stamp()), planarPose(msg.pose().pose())};
}

tf2_msgs::msg::TFMessage toTfMsg(double stamp_s, const std::string& parent, const std::string& child,
                                 const core::Pose2& transform) {
  geometry_msgs::msg::TransformStamped t;
  t.header().stamp(toTimeMsg(stamp_s));
  t.header().frame_id(parent);
  t.child_frame_id(child);
  t.transform().translation().x(transform.x);
  t.transform().translation().y(transform.y);
  t.transform().translation().z(0.0);
  t.transform().rotation(yawToQuaternion(transform.yaw));
  tf2_msgs::msg::TFMessage msg;
  msg.transforms().push_back(std::move(t));
  return msg;
}

core::StampedPose fromOdometryMsg(const nav_msgs::msg::Odometry& msg) {
  return {fromTimeMsg(msg.header().stamp()), planarPose(msg.pose().pose())};
}

}  // namespace lanegeo::dds
