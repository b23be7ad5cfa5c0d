// The /diagnostics side of service_test_support.hpp: a reliable reader for a whole test
// (DiagnosticsMonitor), one-shot reads, and the counters of a sample.
#include "diagnostic_msgs/msg/DiagnosticArrayPubSubTypes.h"
#include "lanegeo/dds/participant.hpp"
#include "lanegeo/dds/topics.hpp"
#include "lanegeo/dds/wait.hpp"
#include "service_test_support.hpp"

namespace lanegeo::test {

namespace {
std::map<std::string, std::string> keyValues(const diagnostic_msgs::msg::DiagnosticArray& msg) {
  std::map<std::string, std::string> out;
  for (const auto& st : msg.status())
    for (const auto& kv : st.values()) out[kv.key()] = kv.value();
  return out;
}
}  // namespace

struct DiagnosticsMonitor::Impl {
  dds::Participant participant;
  eprosima::fastdds::dds::DataReader* reader = nullptr;
  explicit Impl(const dds::ParticipantOptions& o) : participant(o) {}
};

DiagnosticsMonitor::DiagnosticsMonitor(std::uint32_t domain, const std::string& profile) {
  dds::ParticipantOptions o;
  o.profile_file = profile.empty() ? loopbackProfile() : profile;
  o.domain_id = domain;
  o.name = "lanegeo_test_diagnostics_monitor";
  impl_ = std::make_unique<Impl>(o);
  impl_->reader = &impl_->participant.createReader(
      impl_->participant.topic<diagnostic_msgs::msg::DiagnosticArrayPubSubType>(
          dds::topicName("", dds::names::kDiagnostics)),
      dds::readerQos(dds::Reliability::Reliable, 10));
}

DiagnosticsMonitor::~DiagnosticsMonitor() = default;

bool DiagnosticsMonitor::takeUntil(const std::function<bool(const diagnostic_msgs::msg::DiagnosticArray&)>& done,
                                   std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  diagnostic_msgs::msg::DiagnosticArray msg;
  while (std::chrono::steady_clock::now() < deadline) {
    if (dds::takeOne(*impl_->reader, msg, std::chrono::milliseconds(200)) && done(msg)) return true;
  }
  return false;
}

std::map<std::string, std::string> DiagnosticsMonitor::waitFor(
    const std::function<bool(const std::map<std::string, std::string>&)>& predicate,
    std::chrono::milliseconds timeout) {
  std::map<std::string, std::string> last;
  takeUntil(
      [&](const diagnostic_msgs::msg::DiagnosticArray& msg) {
        last = keyValues(msg);
        return predicate(last);
      },
      timeout);
  return last;
}

DiagnosticsByHardware DiagnosticsMonitor::waitForEach(const std::function<bool(const DiagnosticsByHardware&)>& predicate,
                                                      std::chrono::milliseconds timeout) {
  DiagnosticsByHardware last;
  takeUntil(
      [&](const diagnostic_msgs::msg::DiagnosticArray& msg) {
        last.clear();
        for (const auto& st : msg.status())
          for (const auto& kv : st.values()) last[st.hardware_id()][kv.key()] = kv.value();
        return predicate(last);
      },
      timeout);
  return last;
}

std::map<std::string, std::string> readDiagnostics(std::uint32_t domain,
                                                   std::chrono::milliseconds timeout) {
  return DiagnosticsMonitor(domain).waitFor([](const auto&) { return true; }, timeout);
}

std::uint64_t counter(const std::map<std::string, std::string>& d, const std::string& key) {
  const auto it = d.find(key);
  return it == d.end() ? 0 : std::stoull(it->second);
}

}  // namespace lanegeo::test
