// Publishes a ReplayInput to the service through a ServiceLink: the odometry that brackets
// each frame's stamp first, then the frame; paced by the stamps (scaled by a rate) or
// closed-loop (the next frame goes out when the pose of the previous one has arrived, or
// after a counted timeout). Keeps its place, so successive runs continue the drive.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "dds_replay_input.hpp"
#include "dds_service_link.hpp"

namespace lanegeo::cli {

struct ReplaySettings {
  bool closed_loop = false;
  /// Open loop: detection frames go out at their stamp spacing divided by this; <= 0 or
  /// infinite = back to back (the wall-clock rate of `frames_per_s`, if set, wins).
  double rate = 1.0;
  /// Open loop at a fixed frame rate (frames per wall-clock second) instead; 0 = unused.
  double frames_per_s = 0.0;
  /// Closed loop: per frame. Open loop: how long to wait after the last frame for the
  /// poses still under way.
  std::chrono::milliseconds pose_timeout{2000};
  std::size_t max_frames = std::numeric_limits<std::size_t>::max();
};

struct ReplayResult {
  std::size_t frames_sent = 0;
  std::size_t odometry_sent = 0;
  std::size_t write_failures = 0;
  std::size_t poses_received = 0;  // poses whose stamp is one of the frames sent
  std::size_t timed_out = 0;       // frames sent with neither pose nor status in time
  /// Closed loop: frames the service answered with a status but no pose (it dropped them).
  std::size_t dropped_by_service = 0;
  double wall_s = 0.0;             // first frame published .. last pose (or timeout)
  /// Publish-to-pose latency of each frame that got its pose, in sending order (ms).
  std::vector<double> latency_ms;
  std::vector<std::int64_t> latency_keys;  // the stamp key of each latency_ms
  std::vector<std::int64_t> frame_keys;  // stamp keys of the frames sent
  bool input_ended = false;             // the drive has no frames left
};

class Replayer {
 public:
  Replayer(ServiceLink& link, ReplayInput& input) : link_(link), input_(input) {}

  /// Sends up to settings.max_frames further frames. Throws what the input throws (a bad
  /// dataset line) and std::invalid_argument for a stamp the message cannot carry.
  ReplayResult run(const ReplaySettings& settings);

 private:
  void publishOdometryUpTo(double stamp, ReplayResult& result);
  void awaitAnswer(std::int64_t key, std::chrono::milliseconds timeout, ReplayResult& result);

  ServiceLink& link_;
  ReplayInput& input_;
  std::size_t odometry_index_ = 0;
};

}  // namespace lanegeo::cli
