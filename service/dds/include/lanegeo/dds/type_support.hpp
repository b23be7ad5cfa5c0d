// The type support every lanegeo participant registers (Participant::topic<T>): a
// fastddsgen PubSubType whose deserialize never throws.
//
// The generated deserialize catches only Fast-CDR's NotEnoughMemoryException. A payload
// whose encapsulation header names an unknown CDR kind (e.g. bytes 00 04) makes Fast-CDR's
// read_encapsulation throw BadParamException, and an exhausted allocation throws
// std::bad_alloc; either escapes through DataReader::take_next_sample into the reader's
// listener and ends the process (std::terminate), so one malformed sample from any
// participant on the domain stopped lanegeo-service (found by tests/fuzz/fuzz_cdr_*).
// Here every exception is a refused payload: Fast DDS then drops the sample.
#pragma once

#include <fastdds/rtps/common/SerializedPayload.h>

#include <atomic>
#include <cstdint>

namespace lanegeo::dds {

/// Payloads refused by a GuardedTypeSupport's deserialize (all types, this process).
inline std::atomic<std::uint64_t>& refusedPayloads() {
  static std::atomic<std::uint64_t> count{0};
  return count;
}

template <class PubSubType>
class GuardedTypeSupport : public PubSubType {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      if (PubSubType::deserialize(payload, data)) return true;
    } catch (...) {  // BadParamException, std::bad_alloc, anything else
    }
    refusedPayloads()++;
    return false;
  }
};

}  // namespace lanegeo::dds
