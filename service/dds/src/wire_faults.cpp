#include "lanegeo/dds/wire_faults.hpp"

#include <fastdds/rtps/transport/ChainingTransport.h>
#include <fastdds/rtps/transport/ChainingTransportDescriptor.h>

#include <cmath>
#include <mutex>
#include <random>

#include "lanegeo/dds/participant.hpp"

namespace lanegeo::dds {

namespace rtps = eprosima::fastdds::rtps;
using eprosima::fastrtps::rtps::octet;

namespace {

constexpr std::size_t kRtpsHeaderBytes = 20;  // "RTPS", version, vendor, GUID prefix
constexpr std::size_t kSubmessageHeaderBytes = 4;
constexpr std::uint8_t kData = 0x15;
constexpr std::uint8_t kDataFrag = 0x16;
// DATA and DATA_FRAG: extraFlags (2), octetsToInlineQos (2), readerId (4), writerId (4);
// the writer's entityKind is the writerId's last byte.
constexpr std::size_t kWriterKindOffset = kSubmessageHeaderBytes + 2 + 2 + 4 + 3;
// Builtin entities have the two top bits of their kind set (0xC0).
constexpr std::uint8_t kBuiltinKindMask = 0xC0;

class LossyTransport : public rtps::ChainingTransport {
 public:
  LossyTransport(const rtps::ChainingTransportDescriptor& d, const WireFaults& f)
      : rtps::ChainingTransport(d), fraction_(f.drop_fraction), counters_(f.counters), random_(f.seed) {}

  // The wrapped transport's own settings (whitelist, sizes) are what Fast DDS consults.
  rtps::TransportDescriptorInterface* get_configuration() override {
    return low_level_transport_->get_configuration();
  }

  bool send(eprosima::fastrtps::rtps::SenderResource* low, const octet* buffer, std::uint32_t size,
            eprosima::fastrtps::rtps::LocatorsIterator* begin,
            eprosima::fastrtps::rtps::LocatorsIterator* end,
            const std::chrono::steady_clock::time_point& timeout) override {
    if (carriesUserData(buffer, size) && drop()) return true;  // "sent", as a lossy link does
    return low->send(buffer, size, begin, end, timeout);
  }

  void receive(rtps::TransportReceiverInterface* next, const octet* buffer, std::uint32_t size,
               const eprosima::fastrtps::rtps::Locator_t& local,
               const eprosima::fastrtps::rtps::Locator_t& remote) override {
    next->OnDataReceived(buffer, size, local, remote);
  }

 private:
  bool drop() {
    std::lock_guard<std::mutex> lock(mutex_);
    const bool lost = uniform_(random_) < fraction_;
    if (counters_) {
      counters_->user_data_messages++;
      if (lost) counters_->dropped++;
    }
    return lost;
  }

  double fraction_;
  std::shared_ptr<WireFaultCounters> counters_;
  std::mutex mutex_;
  std::mt19937_64 random_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
};

struct LossyDescriptor : rtps::ChainingTransportDescriptor {
  LossyDescriptor(std::shared_ptr<rtps::TransportDescriptorInterface> low, const WireFaults& f)
      : rtps::ChainingTransportDescriptor(std::move(low)), faults(f) {}
  rtps::TransportInterface* create_transport() const override { return new LossyTransport(*this, faults); }
  WireFaults faults;
};

}  // namespace

bool carriesUserData(const std::uint8_t* message, std::size_t size) {
  if (message == nullptr || size < kRtpsHeaderBytes || message[0] != 'R' || message[1] != 'T' ||
      message[2] != 'P' || message[3] != 'S') {
    return false;
  }
  std::size_t at = kRtpsHeaderBytes;
  // Each pass moves `at` forward by at least one submessage header: bounded by size / 4.
  while (at + kSubmessageHeaderBytes <= size) {
    const std::uint8_t id = message[at];
    const bool little_endian = (message[at + 1] & 0x01U) != 0;
    const std::size_t length = little_endian
                                   ? static_cast<std::size_t>(message[at + 2] | (message[at + 3] << 8))
                                   : static_cast<std::size_t>((message[at + 2] << 8) | message[at + 3]);
    if ((id == kData || id == kDataFrag) && at + kWriterKindOffset < size &&
        (message[at + kWriterKindOffset] & kBuiltinKindMask) == 0) {
      return true;
    }
    if (length == 0) return false;  // the last submessage runs to the end of the message
    at += kSubmessageHeaderBytes + length;
  }
  return false;
}

void applyWireFaults(eprosima::fastdds::dds::DomainParticipantQos& qos, const WireFaults& faults) {
  if (!std::isfinite(faults.drop_fraction) || faults.drop_fraction < 0.0 || faults.drop_fraction > 1.0) {
    throw DdsError("wire faults: drop fraction " + std::to_string(faults.drop_fraction) +
                   " is outside [0, 1]");
  }
  if (!faults.active()) return;
  auto& transports = qos.transport();
  if (transports.use_builtin_transports || transports.user_transports.empty()) {
    throw DdsError("wire faults: the DDS profile must turn the builtin transports off and list its own");
  }
  for (auto& t : transports.user_transports) t = std::make_shared<LossyDescriptor>(t, faults);
}

}  // namespace lanegeo::dds
