// Shared by the DDS integration tests: loopback-only participants, bounded waits.
#pragma once

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <thread>

#include "lanegeo/dds/participant.hpp"
#include "lanegeo/dds/wait.hpp"

namespace lanegeo::test {

/// A DDS domain of this test process's own (100..199), so test processes running at the
/// same time never see each other's samples.
inline std::uint32_t testDomain() { return 100U + static_cast<std::uint32_t>(getpid()) % 100U; }

inline void disableIntraprocessDelivery() { dds::disableIntraprocessDelivery(); }

inline bool waitForMatch(eprosima::fastdds::dds::DataWriter& writer, int count) {
  return dds::waitForMatch(writer, count, std::chrono::seconds(10));
}

template <class T>
bool takeOne(eprosima::fastdds::dds::DataReader& reader, T& sample) {
  return dds::takeOne(reader, sample, std::chrono::seconds(10));
}

}  // namespace lanegeo::test
