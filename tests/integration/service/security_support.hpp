// Shared by the DDS Security tests: a keystore made by config/security/make-keystore.sh in
// a temporary directory (never in the repository), an identity's security properties read
// from the profile the script wrote for it, and a transport that records every UDP payload
// a participant sends or receives (a ChainingTransport over the loopback UDPv4 transport).
#pragma once

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/rtps/transport/ChainingTransport.h>
#include <fastdds/rtps/transport/ChainingTransportDescriptor.h>

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "service_test_support.hpp"

namespace lanegeo::test {

/// make-keystore.sh KEYSTORE; throws with the script's output when it fails.
void makeKeystore(const std::string& keystore, const std::string& work_dir);
/// KEYSTORE/enclaves/lanegeo/NAME/lanegeo-secure.xml.
std::string enclaveProfile(const std::string& keystore, const std::string& name);
/// The <property> name/value pairs of a profile file (the dds.sec.* settings).
std::vector<std::pair<std::string, std::string>> profileProperties(const std::string& profile);
/// Replaces `qos`'s security properties by those of `profile`.
void useSecurityOf(const std::string& profile, eprosima::fastdds::dds::DomainParticipantQos& qos);

/// Every datagram a CaptureTransport sent or received, concatenated.
class WireCapture {
 public:
  void add(const std::uint8_t* data, std::uint32_t size);
  std::vector<std::uint8_t> bytes() const;
  std::size_t datagrams() const;
  /// Whether `pattern` occurs anywhere in the captured bytes.
  bool contains(const std::vector<std::uint8_t>& pattern) const;

 private:
  mutable std::mutex mutex_;
  std::vector<std::uint8_t> bytes_;
  std::size_t datagrams_ = 0;
};

/// The little-endian bytes of a double (how CDR puts it on the wire on this host).
std::vector<std::uint8_t> bytesOf(double value);
std::vector<std::uint8_t> bytesOf(const std::string& text);

/// Replaces the participant's transports by one CaptureTransport over the first user
/// transport of `qos` (the loopback UDPv4 one of our profiles), recording into `capture`.
void captureWire(eprosima::fastdds::dds::DomainParticipantQos& qos, std::shared_ptr<WireCapture> capture);

}  // namespace lanegeo::test
