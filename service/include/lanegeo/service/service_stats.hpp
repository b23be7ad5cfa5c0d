// Counters of what the service received, processed and dropped (by reason), and the
// per-frame latency over the last minute. Written by listeners and the worker (atomics),
// read by the diagnostics publisher.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <deque>
#include <mutex>
#include <vector>

namespace lanegeo::service {

/// Why a detection frame produced no pose.
enum class DropReason : std::size_t {
  QueueOverflow,       // the worker fell behind; the oldest queued frame was dropped
  NoOdometry,          // no odometry received yet
  OdometryNotCovered,  // odometry never reached the frame's stamp within odometry.wait_ms
  OdometryTooOld,      // the frame is older than the odometry kept
  OdometryGap,         // the bracketing odometry poses are too far apart
  InvalidStamp,        // NaN/Inf stamp (reported by the Localizer)
  OutOfOrder,          // stamp not after the previous frame's
  InvalidPrior,        // NaN/Inf or absurd prior pose
  InternalError,       // the method failed on this frame (state reset)
  kCount
};

const char* toString(DropReason reason);

struct LatencySummary {
  std::size_t samples = 0;
  double p50_ms = 0.0;
  double p99_ms = 0.0;
  double max_ms = 0.0;
};

/// Nearest-rank p50/p99 and the maximum of `values` (zeros when empty).
LatencySummary summarizeLatency(std::vector<double> values);

/// Millisecond samples with their time, the last minute (and at most 60000) kept.
class TimedSamples {
 public:
  void record(double ms);
  /// Appends the samples recorded in [since, until) to `out`.
  void appendBetween(std::chrono::steady_clock::time_point since, std::chrono::steady_clock::time_point until,
                     std::vector<double>& out) const;

 private:
  mutable std::mutex mutex_;
  std::deque<std::pair<std::chrono::steady_clock::time_point, double>> samples_;
};

class ServiceStats {
 public:
  std::atomic<std::uint64_t> frames_received{0};
  std::atomic<std::uint64_t> frames_processed{0};
  std::atomic<std::uint64_t> odometry_received{0};
  // Input samples lost before they reached the service (gaps in a best-effort writer's
  // sequence numbers): never received, so not in frames_received / odometry_received.
  std::atomic<std::uint64_t> frames_lost_in_transit{0};
  std::atomic<std::uint64_t> odometry_lost_in_transit{0};
  std::atomic<std::uint64_t> odometry_rejected_nonfinite{0};
  std::atomic<std::uint64_t> odometry_rejected_out_of_order{0};
  std::atomic<std::uint64_t> odometry_clock_jumps{0};  // clock jumps back (odometry.clock_jump_s)
  // Detection points with a NaN/Inf coordinate (the Localizer ignores them; the frame goes on).
  std::atomic<std::uint64_t> detection_points_rejected_nonfinite{0};
  std::atomic<std::uint64_t> initial_poses_received{0};
  std::atomic<std::uint64_t> initial_poses_applied{0};   // the Localizer re-initialised
  std::atomic<std::uint64_t> initial_poses_rejected{0};  // another frame_id, or not finite
  std::atomic<std::uint64_t> map_requests{0};
  std::atomic<std::uint64_t> map_requests_failed{0};

  void drop(DropReason reason) { dropped_[static_cast<std::size_t>(reason)]++; }
  std::uint64_t dropped(DropReason reason) const { return dropped_[static_cast<std::size_t>(reason)]; }
  std::uint64_t droppedTotal() const;

  /// Records one frame's latency (receipt to publication).
  void recordLatency(double ms);
  /// Percentiles over the last `window` (default one minute).
  LatencySummary latency(std::chrono::seconds window = std::chrono::seconds(60)) const;
  /// The method's own time of one frame (the Localizer's total).
  void recordProcessing(double ms) { processing_.record(ms); }
  /// The samples of [since, until) appended to `out` (the fleet's per-shard percentiles).
  void appendLatencies(std::chrono::steady_clock::time_point since, std::chrono::steady_clock::time_point until,
                       std::vector<double>& out) const {
    latencies_.appendBetween(since, until, out);
  }
  void appendProcessing(std::chrono::steady_clock::time_point since, std::chrono::steady_clock::time_point until,
                        std::vector<double>& out) const {
    processing_.appendBetween(since, until, out);
  }

 private:
  std::array<std::atomic<std::uint64_t>, static_cast<std::size_t>(DropReason::kCount)> dropped_{};
  TimedSamples latencies_;
  TimedSamples processing_;
};

}  // namespace lanegeo::service
