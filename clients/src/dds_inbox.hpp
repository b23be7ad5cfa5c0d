// A reader listener that copies every valid sample it takes into a list, with its arrival
// time and its stamp key, and lets the command thread wait (bounded) for a stamp or a count.
// The listener only copies; all the work happens in the command's own thread.
#pragma once

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <unordered_set>
#include <vector>

#include "dds_client.hpp"

namespace lanegeo::cli {

template <class Msg>
class SampleInbox : public eprosima::fastdds::dds::DataReaderListener {
 public:
  using Clock = std::chrono::steady_clock;
  struct Entry {
    Msg msg;
    std::int64_t stamp_key = 0;  // stampKey(msg.header().stamp())
    Clock::time_point received;
  };

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    constexpr int kMaxTakesPerCall = 10000;  // bounded; the next call takes the rest
    Msg msg;
    eprosima::fastdds::dds::SampleInfo info;
    for (int i = 0; i < kMaxTakesPerCall; ++i) {
      if (reader->take_next_sample(&msg, &info) != ReturnCode_t::RETCODE_OK) break;
      if (!info.valid_data) continue;
      const auto now = Clock::now();
      const std::int64_t key = stampKey(msg.header().stamp());
      {
        std::lock_guard<std::mutex> lock(mutex_);
        entries_.push_back({msg, key, now});
        keys_.insert(key);
      }
      changed_.notify_all();
    }
  }

  /// Waits until a sample with this stamp key has arrived; false after `timeout`.
  bool waitForKey(std::int64_t key, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, timeout, [&] { return keys_.count(key) > 0; });
  }

  /// Waits until at least `count` samples have arrived; false after `timeout`.
  bool waitForCount(std::size_t count, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, timeout, [&] { return entries_.size() >= count; });
  }

  bool hasKey(std::int64_t key) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return keys_.count(key) > 0;
  }

  std::size_t size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return entries_.size();
  }

  /// Forgets every sample taken so far (a long run keeps its memory bounded).
  void clear() {
    std::lock_guard<std::mutex> lock(mutex_);
    entries_.clear();
    keys_.clear();
  }

  /// A copy of the samples from index `from` on (arrival order).
  std::vector<Entry> entries(std::size_t from = 0) const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (from >= entries_.size()) return {};
    return std::vector<Entry>(entries_.begin() + static_cast<std::ptrdiff_t>(from), entries_.end());
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<Entry> entries_;
  std::unordered_set<std::int64_t> keys_;
};

}  // namespace lanegeo::cli
