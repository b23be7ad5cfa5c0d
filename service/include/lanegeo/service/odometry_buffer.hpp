// Time-ordered, bounded buffer of odometry poses, filled by the DDS listener and read by
// the worker, which interpolates the prior at each detection stamp. Thread-safe; every
// operation is O(log n) under a short lock, so the listener never blocks for long.
#pragma once

#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>

#include "lanegeo/core/se2.hpp"
#include "lanegeo/service/service_config.hpp"

namespace lanegeo::service {

enum class OdometryPush {
  Accepted,
  NonFinite,
  OutOfOrder,     // rejected: not after the newest pose
  ClockJumpBack,  // accepted: the clock jumped back, the buffer restarted (config.clock_jump_s)
};

enum class PriorStatus {
  Ok,          // interpolated (or held within max_extrapolation_s)
  NotCovered,  // stamp later than the newest pose (+ extrapolation): wait or drop
  TooOld,      // stamp before the oldest pose kept
  Gap,         // bracketing poses more than max_gap_s apart
  Empty,       // no odometry at all
};

const char* toString(PriorStatus status);

struct Prior {
  PriorStatus status = PriorStatus::Empty;
  core::Pose2 pose;
};

class OdometryBuffer {
 public:
  explicit OdometryBuffer(const OdometryConfig& config) : config_(config) {}

  /// Appends a pose; rejects non-finite values and stamps not after the newest one.
  /// The oldest pose is dropped beyond buffer_size. The config.clock_jump_samples-th
  /// consecutive sample more than config.clock_jump_s older than the newest (each after the
  /// one before it) replaces the buffer with that run: ClockJumpBack.
  OdometryPush push(const core::StampedPose& pose);
  /// The prior at `stamp`, interpolated between the bracketing poses.
  Prior priorAt(double stamp) const;
  /// Stamp of the newest pose, if any.
  std::optional<double> newestStamp() const;
  /// Whether a frame at `stamp` that priorAt() finds NotCovered is worth waiting for: it is
  /// at most max_gap_s past the newest pose. Further ahead, a real-time odometry stream
  /// cannot deliver that much of its time within odometry.wait_ms without a gap the prior
  /// may not span (a camera clock that is off, a stalled odometry): the frame is dropped
  /// at once instead of holding a worker for the wait.
  bool worthWaiting(double stamp) const;
  std::size_t size() const;

 private:
  OdometryConfig config_;
  mutable std::mutex mutex_;
  std::deque<core::StampedPose> poses_;
  std::deque<core::StampedPose> jump_run_;  // candidate samples of a clock jump back
};

}  // namespace lanegeo::service
