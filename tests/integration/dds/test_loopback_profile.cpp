// The loopback profile really keeps a participant on 127.0.0.1: its QoS (transports,
// locators, initial peers) and what a second participant discovers of it.
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <vector>

#include "dds_test_support.hpp"
#include "lanegeo/dds/participant.hpp"

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
using lanegeo::dds::Participant;
using lanegeo::dds::ParticipantOptions;

std::string address(const rtps::Locator_t& l) { return rtps::IPLocator::toIPv4string(l); }

void expectAllLoopback(const rtps::LocatorList_t& list, const char* what) {
  for (const auto& l : list) {
    EXPECT_EQ(l.kind, LOCATOR_KIND_UDPv4) << what;
    EXPECT_EQ(address(l), "127.0.0.1") << what;
  }
}

TEST(LoopbackProfile, ParticipantQosUsesOnlyTheLoopbackUdpTransport) {
  ParticipantOptions options;
  options.domain_id = lanegeo::test::testDomain();
  Participant p(options);
  const fdds::DomainParticipantQos qos = p.get().get_qos();

  EXPECT_FALSE(qos.transport().use_builtin_transports) << "UDP on all interfaces / SHM must be off";
  ASSERT_EQ(qos.transport().user_transports.size(), 1U);
  auto udp = std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(
      qos.transport().user_transports.front());
  ASSERT_NE(udp, nullptr) << "the only transport must be UDPv4";
  EXPECT_EQ(udp->interfaceWhiteList, std::vector<std::string>{"127.0.0.1"});

  const auto& builtin = qos.wire_protocol().builtin;
  ASSERT_FALSE(builtin.metatrafficUnicastLocatorList.empty());
  expectAllLoopback(builtin.metatrafficUnicastLocatorList, "metatraffic unicast");
  EXPECT_TRUE(builtin.metatrafficMulticastLocatorList.empty()) << "no multicast discovery";
  ASSERT_FALSE(builtin.initialPeersList.empty());
  expectAllLoopback(builtin.initialPeersList, "initial peers");
  ASSERT_FALSE(qos.wire_protocol().default_unicast_locator_list.empty());
  expectAllLoopback(qos.wire_protocol().default_unicast_locator_list, "default unicast");
  EXPECT_TRUE(qos.wire_protocol().default_multicast_locator_list.empty());
}

/// Records the locators remote participants announce.
class DiscoveryRecorder : public fdds::DomainParticipantListener {
 public:
  void on_participant_discovery(fdds::DomainParticipant*,
                                rtps::ParticipantDiscoveryInfo&& info) override {
    if (info.status != rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT) return;
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& l : info.info.metatraffic_locators.unicast) unicast_.push_back(l);
    for (const auto& l : info.info.default_locators.unicast) unicast_.push_back(l);
    multicast_ += info.info.metatraffic_locators.multicast.size() +
                  info.info.default_locators.multicast.size();
    discovered_ = true;
  }
  bool discovered() const { return discovered_; }
  std::vector<rtps::Locator_t> unicast() {
    std::lock_guard<std::mutex> lock(mutex_);
    return unicast_;
  }
  std::size_t multicast() {
    std::lock_guard<std::mutex> lock(mutex_);
    return multicast_;
  }

 private:
  std::mutex mutex_;
  std::vector<rtps::Locator_t> unicast_;
  std::size_t multicast_ = 0;
  std::atomic<bool> discovered_{false};
};

TEST(LoopbackProfile, PeersDiscoverEachOtherAndAnnounceOnlyLoopbackUnicastLocators) {
  DiscoveryRecorder recorder;
  ParticipantOptions options;
  options.domain_id = lanegeo::test::testDomain();
  options.name = "observer";
  Participant observer(options, &recorder);
  options.name = "announcer";
  Participant announcer(options);
  for (int i = 0; i < 500 && !recorder.discovered(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_TRUE(recorder.discovered()) << "no discovery within 5 s over unicast loopback";
  const auto unicast = recorder.unicast();
  ASSERT_FALSE(unicast.empty());
  for (const auto& l : unicast) EXPECT_EQ(address(l), "127.0.0.1");
  EXPECT_EQ(recorder.multicast(), 0U);
}

TEST(LoopbackProfile, MissingProfileFileIsAClearError) {
  ParticipantOptions options;
  options.profile_file = "/nonexistent/lanegeo/profile.xml";
  try {
    Participant p(options);
    FAIL() << "expected DdsError";
  } catch (const lanegeo::dds::DdsError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/lanegeo/profile.xml"), std::string::npos);
  }
}

}  // namespace
