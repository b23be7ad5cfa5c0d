// Listeners of the service's DDS nodes: readers whose listener only takes samples and
// hands them on, and the reply writer's match tracking for load_map. Private to
// lanegeo_service.
#pragma once

#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <set>

namespace lanegeo::service {

// A listener drains at most this many samples per callback, so it always returns soon.
constexpr int kMaxTakesPerCallback = 256;

/// Called with the number of samples a best-effort reader saw lost in transit (gaps in the
/// writer's sequence numbers) since the previous call.
using LostHandler = std::function<void(std::uint64_t)>;

/// Takes every available sample of type Msg and hands it to `handle`; reports samples lost
/// in transit to `lost` (if set).
template <class Msg, class Handle>
class TakingListener : public eprosima::fastdds::dds::DataReaderListener {
 public:
  TakingListener(Handle handle, LostHandler lost) : handle_(std::move(handle)), lost_(std::move(lost)) {}
  void on_sample_lost(eprosima::fastdds::dds::DataReader*,
                      const eprosima::fastdds::dds::SampleLostStatus& status) override {
    if (lost_ && status.total_count_change > 0) lost_(static_cast<std::uint64_t>(status.total_count_change));
  }
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    eprosima::fastdds::dds::SampleInfo info;
    for (int i = 0; i < kMaxTakesPerCallback; ++i) {
      if (reader->take_next_sample(&msg_, &info) != ReturnCode_t::RETCODE_OK) return;
      if (info.valid_data) handle_(msg_, info);
    }
  }

 private:
  Handle handle_;
  LostHandler lost_;
  Msg msg_;  // reused buffer: only this listener's thread touches it
};

template <class Msg, class Handle>
std::unique_ptr<eprosima::fastdds::dds::DataReaderListener> makeListener(Handle h, LostHandler lost = {}) {
  return std::make_unique<TakingListener<Msg, Handle>>(std::move(h), std::move(lost));
}

/// Tracks which readers the reply writer is matched with (DataWriter::
/// get_matched_subscriptions is not supported by Fast DDS 2.9).
class ReplyMatchListener : public eprosima::fastdds::dds::DataWriterListener {
 public:
  using Guid = eprosima::fastrtps::rtps::GUID_t;
  void on_publication_matched(eprosima::fastdds::dds::DataWriter*,
                              const eprosima::fastdds::dds::PublicationMatchedStatus& s) override {
    const Guid guid = eprosima::fastrtps::rtps::iHandle2GUID(s.last_subscription_handle);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (s.current_count_change > 0) matched_.insert(guid); else matched_.erase(guid);
    }
    cv_.notify_all();
  }
  bool waitFor(const Guid& guid, std::chrono::milliseconds wait) {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_for(lock, wait, [&] { return matched_.count(guid) > 0; });
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::set<Guid> matched_;
};

}  // namespace lanegeo::service
