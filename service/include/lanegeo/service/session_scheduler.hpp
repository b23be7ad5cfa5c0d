// The fleet's frame scheduler: one bounded frame queue per vehicle and a pool of worker
// threads. A vehicle is run by at most one worker at a time (its frames in order); workers
// take vehicles in turn, one frame per turn (fair: a busy vehicle waits behind every other
// vehicle with a frame). A full queue drops its vehicle's OLDEST frame, counted against
// that vehicle only. No DDS: tested with a plain process function.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "lanegeo/service/frame_queue.hpp"

namespace lanegeo::service {

class SessionScheduler {
 public:
  using Process = std::function<void(const std::string& vehicle, QueuedFrame&& frame)>;

  /// `workers` threads (0 = one per hardware thread), `queue_size` frames per vehicle.
  SessionScheduler(std::size_t workers, std::size_t queue_size, Process process);
  ~SessionScheduler();
  SessionScheduler(const SessionScheduler&) = delete;
  SessionScheduler& operator=(const SessionScheduler&) = delete;

  void start();
  /// Runs the frames already queued, then joins the workers. Idempotent.
  void stop();

  /// Queues a frame of `vehicle`; returns true when its oldest frame was dropped for it.
  bool push(const std::string& vehicle, QueuedFrame frame);
  /// Forgets `vehicle`: waits until no worker runs it, discards its queued frames and
  /// returns how many. Push no more frames of it before calling this.
  std::size_t remove(const std::string& vehicle);

  std::uint64_t dropped(const std::string& vehicle) const;
  std::size_t queued(const std::string& vehicle) const;
  std::size_t workerCount() const { return worker_count_; }

 private:
  struct Lane {
    std::deque<QueuedFrame> frames;
    bool waiting = false;  // in ready_
    bool running = false;  // a worker runs one of its frames
    std::uint64_t dropped = 0;
  };
  void workerLoop();

  const std::size_t worker_count_;
  const std::size_t queue_size_;
  const Process process_;
  mutable std::mutex mutex_;
  std::condition_variable work_cv_;  // a vehicle became ready, or stop
  std::condition_variable idle_cv_;  // a vehicle's frame finished
  std::map<std::string, Lane> lanes_;
  std::deque<std::string> ready_;  // vehicles with frames and no worker, in turn order
  std::size_t running_ = 0;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace lanegeo::service
