// Fault injection on the wire, for tests and experiments: a participant's UDP transports are
// wrapped in a Fast DDS ChainingTransport that drops a seeded random share of the outgoing
// RTPS messages carrying user samples (DATA or DATA_FRAG submessages of application
// writers). Discovery traffic (builtin writers), heartbeats and acknowledgements pass, so
// the participants still match and a reliable writer repairs its losses; a best-effort
// writer's samples are lost for good, as on a lossy radio link. The wrapped transport keeps
// its own settings (the loopback profile's 127.0.0.1 whitelist stays in force).
#pragma once

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <atomic>
#include <cstdint>
#include <memory>

namespace lanegeo::dds {

/// What a faulty transport did (shared with whoever configured it).
struct WireFaultCounters {
  std::atomic<std::uint64_t> user_data_messages{0};  // outgoing messages with user samples
  std::atomic<std::uint64_t> dropped{0};             // of those, not sent
};

struct WireFaults {
  /// Share of the outgoing messages with user samples that are dropped, in [0, 1].
  double drop_fraction = 0.0;
  /// Seed of the drop decisions (one random draw per such message, in sending order).
  std::uint64_t seed = 1;
  /// Filled by the transport; may be null.
  std::shared_ptr<WireFaultCounters> counters;

  bool active() const { return drop_fraction > 0.0; }
};

/// Wraps every user transport of `qos` in the dropping transport. Throws DdsError when
/// drop_fraction is outside [0, 1] or not finite, or when the QoS uses Fast DDS's builtin
/// transports (they cannot be wrapped: the profile must list its transports).
void applyWireFaults(eprosima::fastdds::dds::DomainParticipantQos& qos, const WireFaults& faults);

/// True when an RTPS message (header included) carries a DATA or DATA_FRAG submessage of a
/// user (non-builtin) writer. Malformed or truncated messages: false.
bool carriesUserData(const std::uint8_t* message, std::size_t size);

}  // namespace lanegeo::dds
