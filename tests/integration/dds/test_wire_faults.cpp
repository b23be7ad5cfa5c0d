// The fault-injecting transport (lanegeo/dds/wire_faults.hpp): which RTPS messages it counts
// as carrying samples, that it drops exactly the seeded share of them and nothing else
// (discovery still matches, a reliable writer repairs its losses), that DDS reports the
// best-effort losses to the reader, and that the loopback whitelist stays in force.
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/rtps/transport/ChainingTransportDescriptor.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <gtest/gtest.h>

#include <cmath>
#include <mutex>
#include <random>
#include <thread>
#include <vector>

#include "dds_test_support.hpp"
#include "lanegeo/dds/topics.hpp"
#include "lanegeo/dds/wire_faults.hpp"
#include "nav_msgs/msg/OdometryPubSubTypes.h"

namespace {

namespace fdds = eprosima::fastdds::dds;
using lanegeo::dds::Participant;
using lanegeo::dds::ParticipantOptions;
using lanegeo::dds::Reliability;
using lanegeo::dds::carriesUserData;

/// An RTPS message: the 20-byte header, then the given submessages.
std::vector<std::uint8_t> rtpsMessage(const std::vector<std::vector<std::uint8_t>>& submessages) {
  std::vector<std::uint8_t> m = {'R', 'T', 'P', 'S', 2, 3, 1, 15};
  m.resize(20, 0xAB);  // GUID prefix
  for (const auto& s : submessages) m.insert(m.end(), s.begin(), s.end());
  return m;
}

/// A DATA (0x15) or DATA_FRAG (0x16) submessage, little endian, whose writer entity has
/// `writer_kind`; `body` bytes follow the writer id (sequence number, payload...).
std::vector<std::uint8_t> dataSubmessage(std::uint8_t id, std::uint8_t writer_kind, std::size_t body = 12) {
  const std::size_t length = 2 + 2 + 4 + 4 + body;
  std::vector<std::uint8_t> s = {id, 0x05, static_cast<std::uint8_t>(length & 0xFFU),
                                 static_cast<std::uint8_t>(length >> 8)};
  const std::uint8_t fixed[] = {0, 0, 16, 0, 0, 0, 0, 0x04, 0, 0, 1, writer_kind};
  s.insert(s.end(), std::begin(fixed), std::end(fixed));
  s.resize(4 + length, 0x11);
  return s;
}

/// INFO_TS (0x09), little endian, 8 bytes of time.
std::vector<std::uint8_t> infoTimestamp() { return {0x09, 0x01, 8, 0, 1, 2, 3, 4, 5, 6, 7, 8}; }

TEST(CarriesUserData, DataOfUserWritersOnlyWhereverItSitsInTheMessage) {
  // User writer kinds: 0x02 (with key), 0x03 (no key). Builtin: 0xC2 (SPDP/SEDP writers).
  auto data_user = rtpsMessage({infoTimestamp(), dataSubmessage(0x15, 0x03)});
  EXPECT_TRUE(carriesUserData(data_user.data(), data_user.size()));
  auto frag_user = rtpsMessage({dataSubmessage(0x16, 0x02)});
  EXPECT_TRUE(carriesUserData(frag_user.data(), frag_user.size()));
  auto builtin = rtpsMessage({infoTimestamp(), dataSubmessage(0x15, 0xC2)});
  EXPECT_FALSE(carriesUserData(builtin.data(), builtin.size()));
  // A builtin DATA first, the user DATA second: found.
  auto second = rtpsMessage({dataSubmessage(0x15, 0xC2), infoTimestamp(), dataSubmessage(0x15, 0x02)});
  EXPECT_TRUE(carriesUserData(second.data(), second.size()));
  // HEARTBEAT (0x07) and ACKNACK (0x06) of a user writer carry no sample.
  auto heartbeat = rtpsMessage({{0x07, 0x01, 4, 0, 0, 0, 1, 0x03}});
  EXPECT_FALSE(carriesUserData(heartbeat.data(), heartbeat.size()));
}

TEST(CarriesUserData, MalformedOrTruncatedMessagesAreNotUserData) {
  auto m = rtpsMessage({dataSubmessage(0x15, 0x03)});
  EXPECT_FALSE(carriesUserData(m.data(), 19));             // shorter than the header
  EXPECT_FALSE(carriesUserData(m.data(), 20 + 4 + 10));    // cut before the writer's kind
  EXPECT_FALSE(carriesUserData(nullptr, 100));
  m[0] = 'X';
  EXPECT_FALSE(carriesUserData(m.data(), m.size()));       // not RTPS
  // A submessage length pointing past the end stops the scan.
  auto longer = rtpsMessage({{0x09, 0x01, 0xFF, 0xFF, 0, 0, 0, 0}, dataSubmessage(0x15, 0x03)});
  EXPECT_FALSE(carriesUserData(longer.data(), longer.size()));
}

TEST(WireFaults, RejectsAShareOutsideZeroToOne) {
  fdds::DomainParticipantQos qos;
  lanegeo::dds::WireFaults f;
  f.drop_fraction = 1.5;
  EXPECT_THROW(lanegeo::dds::applyWireFaults(qos, f), lanegeo::dds::DdsError);
  f.drop_fraction = std::nan("");
  EXPECT_THROW(lanegeo::dds::applyWireFaults(qos, f), lanegeo::dds::DdsError);
  f.drop_fraction = 0.25;  // the default QoS uses the builtin transports: cannot be wrapped
  EXPECT_THROW(lanegeo::dds::applyWireFaults(qos, f), lanegeo::dds::DdsError);
}

/// Records the x of every sample received and the losses DDS reports.
class Recorder : public fdds::DataReaderListener {
 public:
  void on_data_available(fdds::DataReader* reader) override {
    nav_msgs::msg::Odometry m;
    fdds::SampleInfo info;
    // Taken outside `mutex`: Fast DDS calls this with the reader's mutex held (reader, then
    // `mutex`), and take_next_sample locks the reader again: under `mutex` that is the
    // reverse order (TSan: lock-order-inversion).
    while (reader->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      std::lock_guard<std::mutex> lock(mutex);
      received.push_back(static_cast<int>(m.pose().pose().position().x()));
    }
  }
  void on_sample_lost(fdds::DataReader*, const fdds::SampleLostStatus& s) override {
    std::lock_guard<std::mutex> lock(mutex);
    lost = s.total_count;
  }
  std::mutex mutex;
  std::vector<int> received;
  int lost = 0;
};

class WireFaultsOnLoopback : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { lanegeo::test::disableIntraprocessDelivery(); }

  /// Sends `n` odometry samples (x = 0..n-1, one RTPS message each: synchronous writer)
  /// from a participant that drops `fraction` of them, and waits until the reader is idle.
  void sendThrough(double fraction, Reliability reliability, int n) {
    ParticipantOptions rx_options;
    rx_options.domain_id = lanegeo::test::testDomain();
    rx_options.name = "faults_rx";
    ParticipantOptions tx_options = rx_options;
    tx_options.name = "faults_tx";
    tx_options.wire_faults.drop_fraction = fraction;
    tx_options.wire_faults.seed = kSeed;
    tx_options.wire_faults.counters = counters;
    rx = std::make_unique<Participant>(rx_options);
    tx = std::make_unique<Participant>(tx_options);
    rx->createReader(rx->topic<nav_msgs::msg::OdometryPubSubType>("rt/faults"),
                     lanegeo::dds::readerQos(reliability, n), &recorder);
    auto wq = lanegeo::dds::writerQos(reliability, n);
    wq.publish_mode().kind = fdds::SYNCHRONOUS_PUBLISH_MODE;
    wq.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 100000000U);  // 0.1 s
    auto& writer = tx->createWriter(tx->topic<nav_msgs::msg::OdometryPubSubType>("rt/faults"), wq);
    ASSERT_TRUE(lanegeo::test::waitForMatch(writer, 1)) << "discovery must pass the faults";
    nav_msgs::msg::Odometry m;
    for (int i = 0; i < n; ++i) {
      m.pose().pose().position().x(i);
      writer.write(&m);
      std::this_thread::sleep_for(std::chrono::microseconds(700));
    }
    // Until all n arrived or nothing new came for 4 s (a reliable writer repairs after its
    // heartbeats, every 0.1 s here); at most 40 s.
    std::size_t last = 0;
    for (int round = 0, idle = 0; round < 40 && idle < 4; ++round) {
      std::this_thread::sleep_for(std::chrono::seconds(1));
      std::lock_guard<std::mutex> lock(recorder.mutex);
      if (recorder.received.size() == static_cast<std::size_t>(n)) break;
      idle = recorder.received.size() == last ? idle + 1 : 0;
      last = recorder.received.size();
    }
  }

  static constexpr std::uint64_t kSeed = 20261217;
  std::shared_ptr<lanegeo::dds::WireFaultCounters> counters = std::make_shared<lanegeo::dds::WireFaultCounters>();
  Recorder recorder;
  std::unique_ptr<Participant> rx, tx;
};

TEST_F(WireFaultsOnLoopback, BestEffortLosesExactlyTheSeededDrawsAndTheReaderCountsThem) {
  constexpr int kSamples = 2000;
  sendThrough(0.25, Reliability::BestEffort, kSamples);
  // The expectation, drawn independently: message i is dropped when its draw is < 0.25.
  std::mt19937_64 random(kSeed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<int> expected;
  for (int i = 0; i < kSamples; ++i) {
    if (uniform(random) >= 0.25) expected.push_back(i);
  }
  std::lock_guard<std::mutex> lock(recorder.mutex);
  EXPECT_EQ(counters->user_data_messages.load(), static_cast<std::uint64_t>(kSamples));
  EXPECT_EQ(counters->dropped.load(), static_cast<std::uint64_t>(kSamples) - expected.size());
  EXPECT_EQ(recorder.received, expected);
  // DDS counts the gaps it has seen: every index between the first and the last sample
  // received (before the first, the reader cannot tell a loss from a write before it matched).
  ASSERT_FALSE(recorder.received.empty());
  EXPECT_EQ(static_cast<std::size_t>(recorder.lost) + recorder.received.size(),
            static_cast<std::size_t>(recorder.received.back() - recorder.received.front()) + 1U);
  // 25 % of 2000 within 5 sigma (sigma = sqrt(2000 * 0.25 * 0.75) = 19.4).
  EXPECT_NEAR(static_cast<double>(counters->dropped.load()), 500.0, 97.0);
}

TEST_F(WireFaultsOnLoopback, ReliableWriterRepairsHalfTheMessagesLost) {
  constexpr int kSamples = 200;
  sendThrough(0.5, Reliability::Reliable, kSamples);
  std::vector<int> all(kSamples);
  for (int i = 0; i < kSamples; ++i) all[static_cast<std::size_t>(i)] = i;
  std::lock_guard<std::mutex> lock(recorder.mutex);
  EXPECT_EQ(recorder.received, all) << "heartbeats and acknowledgements pass: repairs arrive ("
                                    << recorder.received.size() << " of " << kSamples << ")";
  EXPECT_GT(counters->dropped.load(), 50U);  // first sends and repairs alike are dropped
}

TEST_F(WireFaultsOnLoopback, EverythingDroppedStillMatchesOnTheLoopbackWhitelist) {
  sendThrough(1.0, Reliability::BestEffort, 50);
  std::lock_guard<std::mutex> lock(recorder.mutex);
  EXPECT_TRUE(recorder.received.empty());
  EXPECT_EQ(counters->dropped.load(), 50U);
  const auto transports = tx->get().get_qos().transport().user_transports;
  ASSERT_EQ(transports.size(), 1U);
  auto chain = std::dynamic_pointer_cast<eprosima::fastdds::rtps::ChainingTransportDescriptor>(transports[0]);
  ASSERT_NE(chain, nullptr);
  auto udp = std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(chain->low_level_descriptor);
  ASSERT_NE(udp, nullptr);
  EXPECT_EQ(udp->interfaceWhiteList, std::vector<std::string>{"127.0.0.1"});
}

}  // namespace
