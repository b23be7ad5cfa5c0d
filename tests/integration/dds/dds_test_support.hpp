// Shared by the DDS integration tests: loopback-only participants, bounded waits.
#pragma once

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <thread>

namespace lanegeo::test {

/// A DDS domain of this test process's own (100..199), so test processes running at the
/// same time never see each other's samples.
inline std::uint32_t testDomain() { return 100U + static_cast<std::uint32_t>(getpid()) % 100U; }

/// Makes participants of one process talk through the UDP loopback transport instead of
/// Fast DDS's intra-process shortcut, so a test exercises the real wire path.
inline void disableIntraprocessDelivery() {
  eprosima::fastrtps::LibrarySettingsAttributes settings;
  settings.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(settings);
}

/// Waits (at most `timeout`) until `writer` has matched at least `count` readers.
inline bool waitForMatch(eprosima::fastdds::dds::DataWriter& writer, int count,
                         std::chrono::milliseconds timeout = std::chrono::seconds(10)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  eprosima::fastdds::dds::PublicationMatchedStatus status;
  while (std::chrono::steady_clock::now() < deadline) {
    writer.get_publication_matched_status(status);
    if (status.current_count >= count) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

/// Takes the next sample of `reader`, waiting at most `timeout`.
template <class T>
bool takeOne(eprosima::fastdds::dds::DataReader& reader, T& sample,
             std::chrono::milliseconds timeout = std::chrono::seconds(10)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  eprosima::fastdds::dds::SampleInfo info;
  while (std::chrono::steady_clock::now() < deadline) {
    reader.wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 100000000));
    if (reader.take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK && info.valid_data) {
      return true;
    }
  }
  return false;
}

}  // namespace lanegeo::test
