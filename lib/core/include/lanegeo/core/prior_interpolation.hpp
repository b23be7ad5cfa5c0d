// The prior pose at an arbitrary stamp: the odometry interpolated between the two poses
// that bracket it. The offline runner calls interpolatePose for every detection frame (a
// frame's pose is the prior at the frame's stamp, dataset-format.md); the real-time
// service calls interpolateBetween on its own odometry buffer, so both agree to the bit.
// Header-only: pure arithmetic on core types.
#pragma once

#include <algorithm>
#include <vector>

#include "lanegeo/core/se2.hpp"

namespace lanegeo::core {

struct PoseInterpolationConfig {
  double max_gap_s = 1.0;             // do not bridge odometry gaps longer than this (s)
  double max_extrapolation_s = 0.05;  // hold the first / last pose up to this far outside (s)
};

enum class InterpolationStatus {
  Ok,
  Empty,        // the trajectory has no pose
  BeforeStart,  // stamp earlier than the first pose − max_extrapolation_s
  AfterEnd,     // stamp later than the last pose + max_extrapolation_s
  GapTooLong,   // the bracketing poses are more than max_gap_s apart
};

struct InterpolatedPose {
  InterpolationStatus status = InterpolationStatus::Empty;
  Pose2 pose;  // valid only when status == Ok
  bool ok() const { return status == InterpolationStatus::Ok; }
};

/// Pose at `stamp` on the segment a → b (a.stamp ≤ stamp ≤ b.stamp expected; values
/// outside are extrapolated linearly): translation linear in time, yaw along the shorter
/// arc. If a and b share a stamp, returns a.
inline Pose2 interpolateBetween(const StampedPose& a, const StampedPose& b, double stamp) {
  const double span_s = b.stamp - a.stamp;
  if (!(span_s > 0.0)) return a.pose;
  const double u = (stamp - a.stamp) / span_s;  // 0 at a, 1 at b
  const double dyaw = normalizeAngle(b.pose.yaw - a.pose.yaw);  // shorter arc
  return {a.pose.x + u * (b.pose.x - a.pose.x), a.pose.y + u * (b.pose.y - a.pose.y),
          normalizeAngle(a.pose.yaw + u * dyaw)};
}

/// Pose of `trajectory` (sorted by stamp, non-decreasing; the caller guarantees it, e.g.
/// the TUM reader checks it) at `stamp`. O(log n).
inline InterpolatedPose interpolatePose(const std::vector<StampedPose>& trajectory, double stamp,
                                        const PoseInterpolationConfig& config = {}) {
  InterpolatedPose out;
  if (trajectory.empty()) return out;
  const auto& first = trajectory.front();
  const auto& last = trajectory.back();
  if (stamp < first.stamp || stamp > last.stamp) {
    const bool before = stamp < first.stamp;
    const double outside_s = before ? first.stamp - stamp : stamp - last.stamp;
    out.status = outside_s <= config.max_extrapolation_s
                     ? InterpolationStatus::Ok
                     : (before ? InterpolationStatus::BeforeStart : InterpolationStatus::AfterEnd);
    out.pose = before ? first.pose : last.pose;
    return out;
  }
  // First pose with stamp > `stamp`; its predecessor has stamp ≤ `stamp`.
  const auto upper = std::upper_bound(trajectory.begin(), trajectory.end(), stamp,
                                      [](double s, const StampedPose& p) { return s < p.stamp; });
  out.status = InterpolationStatus::Ok;
  if (upper == trajectory.end()) {  // stamp == last.stamp
    out.pose = last.pose;
    return out;
  }
  const auto& before = *(upper - 1);
  const auto& after = *upper;
  if (stamp == before.stamp) {
    out.pose = before.pose;
  } else if (after.stamp - before.stamp > config.max_gap_s) {
    out.status = InterpolationStatus::GapTooLong;
  } else {
    out.pose = interpolateBetween(before, after, stamp);
  }
  return out;
}

/// Human-readable name of a status, for error messages.
inline const char* toString(InterpolationStatus status) {
  switch (status) {
    case InterpolationStatus::Ok: return "ok";
    case InterpolationStatus::Empty: return "the odometry is empty";
    case InterpolationStatus::BeforeStart: return "stamp before the first odometry pose";
    case InterpolationStatus::AfterEnd: return "stamp after the last odometry pose";
    case InterpolationStatus::GapTooLong: return "odometry gap around the stamp too long";
  }
  return "unknown";
}

}  // namespace lanegeo::core
