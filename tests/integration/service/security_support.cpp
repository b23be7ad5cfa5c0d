#include "security_support.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace lanegeo::test {

namespace frtps = eprosima::fastrtps::rtps;
namespace fdrtps = eprosima::fastdds::rtps;

void makeKeystore(const std::string& keystore, const std::string& work_dir) {
  const auto r = runCommand({"/bin/sh", sourceDir() + "/config/security/make-keystore.sh", keystore}, work_dir,
                            std::chrono::seconds(60));
  if (r.exit_code != 0) throw std::runtime_error("make-keystore.sh " + keystore + ": " + r.out + r.err);
}

std::string enclaveProfile(const std::string& keystore, const std::string& name) {
  return keystore + "/enclaves/lanegeo/" + name + "/lanegeo-secure.xml";
}

std::vector<std::pair<std::string, std::string>> profileProperties(const std::string& profile) {
  std::ifstream in(profile);
  if (!in) throw std::runtime_error(profile + ": cannot read");
  std::stringstream text;
  text << in.rdbuf();
  const std::string xml = text.str();
  static const std::regex property(
      R"(<property>\s*<name>([^<]*)</name>\s*<value>([^<]*)</value>\s*</property>)");
  std::vector<std::pair<std::string, std::string>> out;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), property); it != std::sregex_iterator(); ++it) {
    out.emplace_back((*it)[1], (*it)[2]);
  }
  return out;
}

void useSecurityOf(const std::string& profile, eprosima::fastdds::dds::DomainParticipantQos& qos) {
  auto& properties = qos.properties().properties();
  properties.erase(std::remove_if(properties.begin(), properties.end(),
                                  [](const frtps::Property& p) { return p.name().rfind("dds.sec.", 0) == 0; }),
                   properties.end());
  for (const auto& [name, value] : profileProperties(profile)) properties.emplace_back(name, value);
}

void WireCapture::add(const std::uint8_t* data, std::uint32_t size) {
  std::lock_guard<std::mutex> lock(mutex_);
  bytes_.insert(bytes_.end(), data, data + size);
  datagrams_++;
}

std::vector<std::uint8_t> WireCapture::bytes() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return bytes_;
}

std::size_t WireCapture::datagrams() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return datagrams_;
}

bool WireCapture::contains(const std::vector<std::uint8_t>& pattern) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::search(bytes_.begin(), bytes_.end(), pattern.begin(), pattern.end()) != bytes_.end();
}

std::vector<std::uint8_t> bytesOf(double value) {
  std::vector<std::uint8_t> out(sizeof value);
  std::memcpy(out.data(), &value, sizeof value);
  return out;
}

std::vector<std::uint8_t> bytesOf(const std::string& text) { return {text.begin(), text.end()}; }

namespace {

class CaptureTransport;

struct CaptureDescriptor : fdrtps::ChainingTransportDescriptor {
  CaptureDescriptor(std::shared_ptr<fdrtps::TransportDescriptorInterface> low, std::shared_ptr<WireCapture> c)
      : ChainingTransportDescriptor(std::move(low)), capture(std::move(c)) {}
  fdrtps::TransportInterface* create_transport() const override;
  std::shared_ptr<WireCapture> capture;
};

class CaptureTransport : public fdrtps::ChainingTransport {
 public:
  explicit CaptureTransport(const CaptureDescriptor& d) : ChainingTransport(d), descriptor_(d) {}
  fdrtps::TransportDescriptorInterface* get_configuration() override { return &descriptor_; }

  bool send(frtps::SenderResource* low, const frtps::octet* buffer, std::uint32_t size,
            frtps::LocatorsIterator* begin, frtps::LocatorsIterator* end,
            const std::chrono::steady_clock::time_point& timeout) override {
    descriptor_.capture->add(buffer, size);
    return low->send(buffer, size, begin, end, timeout);
  }
  void receive(fdrtps::TransportReceiverInterface* next, const frtps::octet* buffer, std::uint32_t size,
               const frtps::Locator_t& local, const frtps::Locator_t& remote) override {
    descriptor_.capture->add(buffer, size);
    next->OnDataReceived(buffer, size, local, remote);
  }

 private:
  CaptureDescriptor descriptor_;
};

fdrtps::TransportInterface* CaptureDescriptor::create_transport() const { return new CaptureTransport(*this); }

}  // namespace

void captureWire(eprosima::fastdds::dds::DomainParticipantQos& qos, std::shared_ptr<WireCapture> capture) {
  auto& transports = qos.transport().user_transports;
  if (transports.empty()) throw std::runtime_error("captureWire: the profile has no user transport");
  transports = {std::make_shared<CaptureDescriptor>(transports.front(), std::move(capture))};
}

}  // namespace lanegeo::test
