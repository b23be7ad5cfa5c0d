// Bounded waits on DDS entities, for clients and tests (never used in listeners).
#pragma once

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <chrono>
#include <thread>

namespace lanegeo::dds {

/// Waits (at most `timeout`) until `writer` has matched at least `count` readers.
inline bool waitForMatch(eprosima::fastdds::dds::DataWriter& writer, int count,
                         std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  eprosima::fastdds::dds::PublicationMatchedStatus status;
  while (std::chrono::steady_clock::now() < deadline) {
    writer.get_publication_matched_status(status);
    if (status.current_count >= count) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

/// Waits (at most `timeout`) until `reader` has matched at least `count` writers.
inline bool waitForMatch(eprosima::fastdds::dds::DataReader& reader, int count,
                         std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  eprosima::fastdds::dds::SubscriptionMatchedStatus status;
  while (std::chrono::steady_clock::now() < deadline) {
    reader.get_subscription_matched_status(status);
    if (status.current_count >= count) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

/// Takes the next valid sample of `reader`, waiting at most `timeout`.
template <class T>
bool takeOne(eprosima::fastdds::dds::DataReader& reader, T& sample,
             std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  eprosima::fastdds::dds::SampleInfo info;
  while (std::chrono::steady_clock::now() < deadline) {
    reader.wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 50000000));
    if (reader.take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK && info.valid_data) {
      return true;
    }
  }
  return false;
}

}  // namespace lanegeo::dds
