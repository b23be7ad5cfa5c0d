// A DDS writer of raw serialized payloads under a real type's name (tests only): sends bytes
// the generated type support never would, e.g. a CDR encapsulation it does not know, to see
// what the receiving lanegeo-service does with them (tests/fuzz reproducers on the wire).
#pragma once

#include <fastdds/dds/topic/TopicDataType.hpp>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "lanegeo/dds/participant.hpp"
#include "lanegeo/dds/topics.hpp"

namespace lanegeo::test {

/// Type support whose samples are the payload bytes themselves, named as `Real` (a
/// fastddsgen PubSubType) so it matches the service's readers of that type.
template <class Real>
class RawPayloadType : public eprosima::fastdds::dds::TopicDataType {
 public:
  using Bytes = std::vector<std::uint8_t>;
  RawPayloadType() {
    Real real;
    setName(real.getName());
    m_typeSize = 1 << 16;
    m_isGetKeyDefined = false;
  }
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    const Bytes& bytes = *static_cast<Bytes*>(data);
    if (bytes.size() > payload->max_size) return false;
    std::memcpy(payload->data, bytes.data(), bytes.size());
    payload->length = static_cast<std::uint32_t>(bytes.size());
    return true;
  }
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t*, void*) override { return false; }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data] { return static_cast<std::uint32_t>(static_cast<Bytes*>(data)->size()); };
  }
  void* createData() override { return new Bytes(); }
  void deleteData(void* data) override { delete static_cast<Bytes*>(data); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }
};

/// A reliable writer of raw payloads on `topic` (a DDS topic name, e.g. "rt/odometry").
template <class Real>
class RawSampleWriter {
 public:
  RawSampleWriter(const dds::ParticipantOptions& options, const std::string& topic)
      : participant_(options),
        writer_(participant_.createWriter(participant_.topic<RawPayloadType<Real>>(topic),
                                          dds::writerQos(dds::Reliability::Reliable, 10))) {}
  bool write(std::vector<std::uint8_t> bytes) { return writer_.write(&bytes); }
  /// Waits (at most `timeout`) until a reader matched this writer.
  bool waitForMatch(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    while (std::chrono::steady_clock::now() < deadline) {  // bounded by the deadline
      writer_.get_publication_matched_status(status);
      if (status.current_count > 0) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }

 private:
  dds::Participant participant_;
  eprosima::fastdds::dds::DataWriter& writer_;
};

}  // namespace lanegeo::test
