// Bounded queue of detection frames between the DDS listener and the worker. Under
// overload the OLDEST frame is dropped (the newest detections matter most in real time)
// and counted. push() never blocks beyond a short lock.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>

#include "lanegeo/core/detection_frame.hpp"

namespace lanegeo::service {

struct QueuedFrame {
  core::DetectionFrame frame;
  std::chrono::steady_clock::time_point received;  // when the listener got it
};

class FrameQueue {
 public:
  explicit FrameQueue(std::size_t capacity) : capacity_(capacity == 0 ? 1 : capacity) {}

  /// Appends a frame; returns true when the oldest frame had to be dropped for it.
  bool push(QueuedFrame frame);
  /// Waits at most `timeout` for a frame; nullopt on timeout or after close().
  std::optional<QueuedFrame> pop(std::chrono::milliseconds timeout);
  /// Wakes the worker; later pops return what is left, then nullopt.
  void close();
  std::size_t size() const;
  std::size_t dropped() const;

 private:
  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<QueuedFrame> frames_;
  std::size_t dropped_ = 0;
  bool closed_ = false;
};

}  // namespace lanegeo::service
