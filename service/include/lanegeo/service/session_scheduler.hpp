// The fleet's frame scheduler: one bounded frame queue per vehicle and a pool of worker
// threads. A vehicle is run by at most one worker at a time (its frames in order); workers
// take vehicles in turn, one frame per turn (fair: a busy vehicle waits behind every other
// vehicle with a frame). A full queue drops its vehicle's OLDEST frame, counted against
// that vehicle only. Optionally a vehicle's frames start at most `max_rate_hz` a second:
// a vehicle flooding frames then costs at most that share of a worker, and the excess
// overflows its own queue (without the cap it took a whole worker). No DDS: tested with a
// plain process function.
#pragma once

#include <chrono>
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

  /// `workers` threads (0 = one per hardware thread), `queue_size` frames per vehicle, at
  /// most `max_rate_hz` frame starts per vehicle and second (0 = no cap).
  SessionScheduler(std::size_t workers, std::size_t queue_size, Process process, double max_rate_hz = 0.0);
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
  using Clock = std::chrono::steady_clock;
  struct Lane {
    std::deque<QueuedFrame> frames;
    bool waiting = false;  // in ready_ or deferred_
    bool running = false;  // a worker runs one of its frames
    Clock::time_point not_before{};  // its next frame's earliest start (the rate cap)
    std::uint64_t dropped = 0;
  };
  void workerLoop();
  /// Queues `vehicle` (frames, no worker) in ready_, or in deferred_ until its not_before.
  void makeReady(const std::string& vehicle, Lane& lane);
  /// Moves the vehicles whose not_before has come (all when stopping) to ready_.
  void releaseDeferred();

  const std::size_t worker_count_;
  const std::size_t queue_size_;
  const Process process_;
  const Clock::duration min_interval_;  // 1 / max_rate_hz; zero: no cap
  mutable std::mutex mutex_;
  std::condition_variable work_cv_;  // a vehicle became ready, or stop
  std::condition_variable idle_cv_;  // a vehicle's frame finished
  std::map<std::string, Lane> lanes_;
  std::deque<std::string> ready_;  // vehicles with frames and no worker, in turn order
  std::multimap<Clock::time_point, std::string> deferred_;  // the same, held back by the rate cap
  std::size_t running_ = 0;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace lanegeo::service
