#include "dds_replayer.hpp"

#include <algorithm>
#include <cmath>
#include <thread>
#include <unordered_map>

namespace lanegeo::cli {

using Clock = std::chrono::steady_clock;

void Replayer::publishOdometryUpTo(double stamp, ReplayResult& result) {
  // Every sample up to the stamp, then the first one after it: the service interpolates
  // the prior at the detection stamp between the two samples around it.
  const auto& odo = input_.odometry;
  auto send = [&](std::size_t i) {
    if (link_.publishOdometry(odo[i])) {
      ++result.odometry_sent;
    } else {
      ++result.write_failures;
    }
  };
  while (odometry_index_ < odo.size() && odo[odometry_index_].stamp <= stamp) {
    send(odometry_index_++);
  }
  if (odometry_index_ < odo.size()) send(odometry_index_++);
}

void Replayer::awaitAnswer(std::int64_t key, std::chrono::milliseconds timeout,
                           ReplayResult& result) {
  // The service publishes a status for every frame, with a pose when it processed it; a
  // status alone means it dropped the frame, so the wait ends shortly after the status.
  constexpr std::chrono::milliseconds kSlice{5};
  constexpr std::chrono::milliseconds kPoseAfterStatus{50};
  const auto deadline = Clock::now() + timeout;
  while (Clock::now() < deadline) {
    if (link_.poses().waitForKey(key, kSlice)) return;
    if (link_.status().hasKey(key)) {
      if (!link_.poses().waitForKey(key, kPoseAfterStatus)) ++result.dropped_by_service;
      return;
    }
  }
  ++result.timed_out;
}

ReplayResult Replayer::run(const ReplaySettings& s) {
  ReplayResult result;
  std::unordered_map<std::int64_t, Clock::time_point> published;
  const std::size_t poses_before = link_.poses().size();
  const auto start = Clock::now();
  double first_stamp = std::numeric_limits<double>::quiet_NaN();
  io::DetectionFrame frame;
  const bool paced_by_stamp = s.frames_per_s <= 0.0 && s.rate > 0.0 && std::isfinite(s.rate);
  while (result.frames_sent < s.max_frames) {
    if (!input_.next_frame(frame)) {
      result.input_ended = true;
      break;
    }
    if (std::isnan(first_stamp)) first_stamp = frame.stamp;
    if (!s.closed_loop) {
      double offset_s = 0.0;
      if (s.frames_per_s > 0.0) {
        offset_s = static_cast<double>(result.frames_sent) / s.frames_per_s;
      } else if (paced_by_stamp) {
        offset_s = (frame.stamp - first_stamp) / s.rate;
      }
      std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(
                                                std::chrono::duration<double>(offset_s)));
    }
    publishOdometryUpTo(frame.stamp, result);
    const std::int64_t key = stampKey(frame.stamp);
    const auto sent_at = Clock::now();
    if (!link_.publishFrame(frame)) {
      ++result.write_failures;
      continue;
    }
    ++result.frames_sent;
    result.frame_keys.push_back(key);
    published.emplace(key, sent_at);
    if (s.closed_loop) awaitAnswer(key, s.pose_timeout, result);
  }
  if (!s.closed_loop && !result.frame_keys.empty()) {
    link_.poses().waitForCount(poses_before + result.frames_sent, s.pose_timeout);
  }
  // Pair each frame with the first pose of its stamp.
  std::unordered_map<std::int64_t, Clock::time_point> arrived;
  Clock::time_point last_arrival = start;
  for (const auto& e : link_.poses().entries(poses_before)) {
    if (published.count(e.stamp_key) == 0 || arrived.count(e.stamp_key) > 0) continue;
    arrived.emplace(e.stamp_key, e.received);
    last_arrival = std::max(last_arrival, e.received);
  }
  for (const std::int64_t key : result.frame_keys) {
    const auto it = arrived.find(key);
    if (it == arrived.end()) continue;
    result.latency_ms.push_back(
        std::chrono::duration<double, std::milli>(it->second - published[key]).count());
    result.latency_keys.push_back(key);
  }
  result.poses_received = arrived.size();
  if (!s.closed_loop) {
    result.timed_out = result.frames_sent - result.poses_received;
  } else {
    // A pose that arrived after its frame's wait had ended still counts as received.
    result.timed_out = result.frames_sent - result.poses_received - std::min(
        result.dropped_by_service, result.frames_sent - result.poses_received);
  }
  result.wall_s = std::chrono::duration<double>(
                      (result.timed_out > 0 ? Clock::now() : last_arrival) - start).count();
  return result;
}

}  // namespace lanegeo::cli
