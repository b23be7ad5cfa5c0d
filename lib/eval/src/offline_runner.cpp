#include "lanegeo/eval/offline_runner.hpp"

#include <chrono>
#include <cstdio>
#include <memory>

namespace lanegeo::eval {

bool buildFrame(const io::DetectionFrame& detections,
                const std::vector<core::StampedPose>& odometry,
                const PoseInterpolationConfig& config, core::Frame& frame,
                InterpolationStatus* status) {
  const InterpolatedPose prior = interpolatePose(odometry, detections.stamp, config);
  if (status) *status = prior.status;
  if (!prior.ok()) return false;
  frame.stamp = detections.stamp;
  frame.prior = prior.pose;
  frame.markings = detections.markings;
  return true;
}

OfflineRunResult runOffline(const std::vector<core::StampedPose>& odometry,
                            const FrameSource& source, const FrameStep& step,
                            const OfflineRunConfig& config, const ProgressCallback& progress) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  OfflineRunResult out;
  const auto warn = [&](std::string text) {
    if (out.warnings.size() < config.max_warnings) {
      out.warnings.push_back(std::move(text));
    } else {
      ++out.warnings_suppressed;
    }
  };
  io::DetectionFrame detections;
  core::Frame frame;
  while (out.frames_read < config.max_frames && source(detections)) {
    ++out.frames_read;
    // 1. Prior at the frame's own stamp (never the newest odometry pose).
    InterpolationStatus status = InterpolationStatus::Ok;
    if (!buildFrame(detections, odometry, config.prior_interpolation, frame, &status)) {
      ++out.frames_without_prior;
      char stamp[32];
      std::snprintf(stamp, sizeof stamp, "%.6f", detections.stamp);
      warn(std::string("frame at stamp ") + stamp + " skipped: " + toString(status));
      continue;
    }
    // 2. The method's step, timed here so every method is measured the same way.
    const auto t0 = Clock::now();
    FrameRecord record = step(frame);
    record.processing_time_ms =
        std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    record.stamp = frame.stamp;
    // 3. Collect.
    if (record.has_pose) {
      out.estimate.push_back({record.stamp, record.pose});
      out.estimate_covariance.push_back(record.covariance);
    }
    out.frames.push_back(std::move(record));
    if (progress) progress(out.frames_read);
  }
  if (out.frames_read >= config.max_frames)
    warn("stopped after max_frames = " + std::to_string(config.max_frames) + " frames");
  out.wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();
  return out;
}

FrameSource frameSourceOf(const std::vector<io::DetectionFrame>& frames) {
  auto next = std::make_shared<std::size_t>(0);
  return [&frames, next](io::DetectionFrame& f) {
    if (*next >= frames.size()) return false;
    f = frames[(*next)++];
    return true;
  };
}

}  // namespace lanegeo::eval
