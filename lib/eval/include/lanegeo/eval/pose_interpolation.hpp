// The prior pose at an arbitrary stamp: the odometry interpolated between the two poses
// that bracket it. The offline runner calls it for every detection frame (a frame's pose is
// the prior at the frame's stamp, dataset-format.md); the realtime service can call
// interpolateBetween() on its own odometry buffer.
#pragma once

#include <vector>

#include "lanegeo/core/se2.hpp"

namespace lanegeo::eval {

struct PoseInterpolationConfig {
  double max_gap_s = 1.0;             // do not bridge odometry gaps longer than this
  double max_extrapolation_s = 0.05;  // hold the first / last pose up to this far outside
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
  core::Pose2 pose;  // valid only when status == Ok
  bool ok() const { return status == InterpolationStatus::Ok; }
};

/// Pose at `stamp` on the segment a → b (a.stamp ≤ stamp ≤ b.stamp expected; values
/// outside are extrapolated linearly): translation linear in time, yaw along the shorter
/// arc. If a and b share a stamp, returns a.
core::Pose2 interpolateBetween(const core::StampedPose& a, const core::StampedPose& b,
                               double stamp);

/// Pose of `trajectory` (sorted by stamp, non-decreasing; the caller guarantees it, e.g.
/// the TUM reader checks it) at `stamp`. O(log n).
InterpolatedPose interpolatePose(const std::vector<core::StampedPose>& trajectory,
                                 double stamp, const PoseInterpolationConfig& config = {});

/// Human-readable name of a status, for error messages.
const char* toString(InterpolationStatus status);

}  // namespace lanegeo::eval
