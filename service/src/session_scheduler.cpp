#include "lanegeo/service/session_scheduler.hpp"

#include <algorithm>
#include <iterator>

namespace lanegeo::service {

namespace {

std::size_t workersOrCores(std::size_t workers) {
  if (workers > 0) return workers;
  return std::max<std::size_t>(1, std::thread::hardware_concurrency());
}

}  // namespace

SessionScheduler::SessionScheduler(std::size_t workers, std::size_t queue_size, Process process, double max_rate_hz)
    : worker_count_(workersOrCores(workers)),
      queue_size_(std::max<std::size_t>(1, queue_size)),
      process_(std::move(process)),
      min_interval_(max_rate_hz > 0.0 ? std::chrono::duration_cast<Clock::duration>(
                                            std::chrono::duration<double>(1.0 / max_rate_hz))
                                      : Clock::duration::zero()) {}

SessionScheduler::~SessionScheduler() { stop(); }

void SessionScheduler::start() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!threads_.empty()) return;
  stopping_ = false;
  for (std::size_t i = 0; i < worker_count_; ++i) threads_.emplace_back([this] { workerLoop(); });
}

void SessionScheduler::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  work_cv_.notify_all();
  for (auto& t : threads_) {
    if (t.joinable()) t.join();
  }
  threads_.clear();
}

bool SessionScheduler::push(const std::string& vehicle, QueuedFrame frame) {
  bool dropped = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    Lane& lane = lanes_[vehicle];
    if (lane.frames.size() >= queue_size_) {
      lane.frames.pop_front();
      lane.dropped++;
      dropped = true;
    }
    lane.frames.push_back(std::move(frame));
    if (lane.waiting || lane.running) return dropped;
    makeReady(vehicle, lane);
  }
  work_cv_.notify_one();
  return dropped;
}

void SessionScheduler::makeReady(const std::string& vehicle, Lane& lane) {
  lane.waiting = true;
  if (Clock::now() >= lane.not_before) {
    ready_.push_back(vehicle);
  } else {
    deferred_.emplace(lane.not_before, vehicle);
  }
}

void SessionScheduler::releaseDeferred() {
  const auto now = Clock::now();
  while (!deferred_.empty() && (stopping_ || deferred_.begin()->first <= now)) {
    ready_.push_back(deferred_.begin()->second);
    deferred_.erase(deferred_.begin());
  }
}

std::size_t SessionScheduler::remove(const std::string& vehicle) {
  std::unique_lock<std::mutex> lock(mutex_);
  const auto it = lanes_.find(vehicle);
  if (it == lanes_.end()) return 0;
  idle_cv_.wait(lock, [&] { return !it->second.running; });
  const std::size_t discarded = it->second.frames.size();
  ready_.erase(std::remove(ready_.begin(), ready_.end(), vehicle), ready_.end());
  for (auto d = deferred_.begin(); d != deferred_.end();) d = d->second == vehicle ? deferred_.erase(d) : std::next(d);
  lanes_.erase(it);
  return discarded;
}

std::uint64_t SessionScheduler::dropped(const std::string& vehicle) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = lanes_.find(vehicle);
  return it == lanes_.end() ? 0 : it->second.dropped;
}

std::size_t SessionScheduler::queued(const std::string& vehicle) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = lanes_.find(vehicle);
  return it == lanes_.end() ? 0 : it->second.frames.size();
}

void SessionScheduler::workerLoop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    // Stop once nothing is queued and no frame runs (a running one may requeue its vehicle);
    // a vehicle held back by the rate cap wakes a worker at its time.
    const auto ready = [this] {
      releaseDeferred();
      return !ready_.empty() || (stopping_ && running_ == 0 && deferred_.empty());
    };
    while (!ready()) {
      if (deferred_.empty()) {
        work_cv_.wait(lock);
      } else {
        // A copy: wait_until reads its deadline again after waking, and while this thread
        // waits (unlocked) another worker may release that deferred entry and free its node
        // (ASan: heap-use-after-free in test_fleet_service).
        const Clock::time_point deadline = deferred_.begin()->first;
        work_cv_.wait_until(lock, deadline);
      }
    }
    if (ready_.empty()) {
      work_cv_.notify_all();  // let the other workers see the end too
      return;
    }
    const std::string vehicle = std::move(ready_.front());
    ready_.pop_front();
    Lane& lane = lanes_.at(vehicle);  // std::map: stable while unlocked
    lane.waiting = false;
    lane.running = true;
    lane.not_before = Clock::now() + min_interval_;
    QueuedFrame frame = std::move(lane.frames.front());
    lane.frames.pop_front();
    ++running_;
    lock.unlock();
    process_(vehicle, std::move(frame));
    lock.lock();
    --running_;
    lane.running = false;
    if (!lane.frames.empty()) makeReady(vehicle, lane);  // behind the vehicles already ready
    idle_cv_.notify_all();
    work_cv_.notify_all();
  }
}

}  // namespace lanegeo::service
