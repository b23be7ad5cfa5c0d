// CDR deserialisation as the service's readers do it (tests/fuzz/): the input is the
// serialized payload of one sample (4 bytes of encapsulation, then the CDR body), handed
// to the type support the service registers (dds::Participant::topic<T>), then converted
// to core types by the DDS edge's own functions.
#pragma once

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace lanegeo::fuzz {

/// Deserialises `data` into `msg` with the type support `type`; false when it refuses the
/// payload (the reader then drops the sample). Exceptions escape: a finding.
template <class TypeSupport, class Msg>
bool deserializeSample(TypeSupport& type, const std::uint8_t* data, std::size_t size, Msg& msg) {
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  return type.deserialize(&payload, &msg);
}

}  // namespace lanegeo::fuzz
