#include "lanegeo/eval/pose_interpolation.hpp"

#include <algorithm>

namespace lanegeo::eval {

core::Pose2 interpolateBetween(const core::StampedPose& a, const core::StampedPose& b,
                               double stamp) {
  const double span_s = b.stamp - a.stamp;
  if (!(span_s > 0.0)) return a.pose;
  const double u = (stamp - a.stamp) / span_s;  // 0 at a, 1 at b
  const double dyaw = core::normalizeAngle(b.pose.yaw - a.pose.yaw);  // shorter arc
  return {a.pose.x + u * (b.pose.x - a.pose.x), a.pose.y + u * (b.pose.y - a.pose.y),
          core::normalizeAngle(a.pose.yaw + u * dyaw)};
}

InterpolatedPose interpolatePose(const std::vector<core::StampedPose>& trajectory,
                                 double stamp, const PoseInterpolationConfig& config) {
  InterpolatedPose out;
  if (trajectory.empty()) return out;
  const auto& first = trajectory.front();
  const auto& last = trajectory.back();
  if (stamp < first.stamp) {
    out.status = (first.stamp - stamp <= config.max_extrapolation_s)
                     ? InterpolationStatus::Ok
                     : InterpolationStatus::BeforeStart;
    out.pose = first.pose;
    return out;
  }
  if (stamp > last.stamp) {
    out.status = (stamp - last.stamp <= config.max_extrapolation_s)
                     ? InterpolationStatus::Ok
                     : InterpolationStatus::AfterEnd;
    out.pose = last.pose;
    return out;
  }
  // First pose with stamp > `stamp`; its predecessor has stamp ≤ `stamp`.
  const auto upper = std::upper_bound(
      trajectory.begin(), trajectory.end(), stamp,
      [](double s, const core::StampedPose& p) { return s < p.stamp; });
  if (upper == trajectory.end()) {  // stamp == last.stamp
    out.status = InterpolationStatus::Ok;
    out.pose = last.pose;
    return out;
  }
  const auto& before = *(upper - 1);
  const auto& after = *upper;
  if (stamp == before.stamp) {
    out.status = InterpolationStatus::Ok;
    out.pose = before.pose;
    return out;
  }
  if (after.stamp - before.stamp > config.max_gap_s) {
    out.status = InterpolationStatus::GapTooLong;
    return out;
  }
  out.status = InterpolationStatus::Ok;
  out.pose = interpolateBetween(before, after, stamp);
  return out;
}

const char* toString(InterpolationStatus status) {
  switch (status) {
    case InterpolationStatus::Ok: return "ok";
    case InterpolationStatus::Empty: return "the odometry is empty";
    case InterpolationStatus::BeforeStart: return "stamp before the first odometry pose";
    case InterpolationStatus::AfterEnd: return "stamp after the last odometry pose";
    case InterpolationStatus::GapTooLong: return "odometry gap around the stamp too long";
  }
  return "unknown";
}

}  // namespace lanegeo::eval
