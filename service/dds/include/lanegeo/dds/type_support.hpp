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
//
// The generated getKey of a keyed type (lanegeo_fleet's VehicleState, ShardAnnouncement,
// FleetStatus) serialises the key into a buffer and an MD5 state that are members of the
// one type object a participant registers, so a writer's thread and the receive thread
// computing keys at once (a shard publishing snapshots while it reads the other shards')
// wrote over each other's key (TSan, test_fleet_join): a sample could get another
// instance's handle. Here getKey runs under the type's own mutex (taken last, it calls
// nothing that locks).
#pragma once

#include <fastdds/rtps/common/InstanceHandle.h>
#include <fastdds/rtps/common/SerializedPayload.h>

#include <atomic>
#include <cstdint>
#include <mutex>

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
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle, bool force_md5 = false) override {
    std::lock_guard<std::mutex> lock(key_mutex_);
    return PubSubType::getKey(data, handle, force_md5);
  }

 private:
  std::mutex key_mutex_;  // the generated getKey's member buffers
};

}  // namespace lanegeo::dds
