// DDS Security between participants of this process (issue 12): identities of a keystore
// made by config/security/make-keystore.sh in a temporary directory, the security
// properties of the profiles it wrote, the loopback transport. Lane markings sent by the
// vehicle identity reach the service identity intact, while no coordinate, frame id or type
// name of theirs appears in the UDP payloads (recorded by a ChainingTransport; the same
// samples without security do show them); a participant without credentials, or with an
// identity of another CA, matches nothing; access control refuses what a grant lacks, locally
// and, for a grant the vehicle signed itself, at the service.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include "lanegeo/dds/participant.hpp"
#include "lanegeo/dds/topics.hpp"
#include "lanegeo/dds/wait.hpp"
#include "lanegeo_msgs/msg/LaneMarkingArrayPubSubTypes.h"
#include "lanegeo_msgs/srv/LoadMapPubSubTypes.h"
#include "security_support.hpp"

namespace lanegeo::test {
namespace {

namespace fdds = eprosima::fastdds::dds;
using dds::Participant;
using dds::Reliability;
using MarkingsType = lanegeo_msgs::msg::LaneMarkingArrayPubSubType;

constexpr const char* kTopic = "rt/lane_markings";
constexpr const char* kFrameId = "lanegeo_secret_frame";
constexpr std::chrono::seconds kMatchTimeout{20};
// A participant that should match nothing gets this long after the authorised pair matched.
constexpr std::chrono::seconds kStrangerWait{3};

// 40 coordinates no other traffic carries: x = 4321.123456789 + k/7, y = -876.54321 - k/3.
double markX(int k) { return 4321.123456789 + k / 7.0; }
double markY(int k) { return -876.54321 - k / 3.0; }

lanegeo_msgs::msg::LaneMarkingArray sample(int seq) {
  lanegeo_msgs::msg::LaneMarkingArray msg;
  msg.header().stamp().sec(1000 + seq);
  msg.header().frame_id(kFrameId);
  lanegeo_msgs::msg::LaneMarking marking;
  for (int k = 0; k < 40; ++k) {
    geometry_msgs::msg::Point p;
    p.x(markX(k));
    p.y(markY(k));
    marking.points().push_back(p);
  }
  msg.markings().push_back(marking);
  return msg;
}

class DdsSecurity : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dds::disableIntraprocessDelivery();  // every sample through the (captured) transport
    tmp_ = new TempDir();
    makeKeystore(*tmp_ / "keystore", tmp_->path());
    makeKeystore(*tmp_ / "rogue", tmp_->path());  // another CA, same enclave names
    forgeVehicleGrant();
  }

  /// The vehicle granting itself load_map: the operator's grant with the vehicle's subject,
  /// signed by the rogue CA (the vehicle cannot sign with the real one) as forged/permissions.p7s.
  static void forgeVehicleGrant() {
    std::ifstream in(*tmp_ / "keystore/enclaves/lanegeo/operator/permissions.xml");
    std::stringstream text;
    text << in.rdbuf();
    const std::string xml =
        std::regex_replace(text.str(), std::regex("/lanegeo/operator"), std::string("/lanegeo/vehicle"));
    std::filesystem::create_directories(*tmp_ / "forged");
    std::ofstream(*tmp_ / "forged/permissions.xml") << xml;
    const auto r = runCommand({"/usr/bin/openssl", "smime", "-sign", "-text", "-in", *tmp_ / "forged/permissions.xml",
                               "-out", *tmp_ / "forged/permissions.p7s", "-signer", *tmp_ / "rogue/public/ca.cert.pem",
                               "-inkey", *tmp_ / "rogue/private/ca.key.pem"},
                              tmp_->path(), std::chrono::seconds(30));
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  }
  static void TearDownTestSuite() { delete tmp_; }

  /// A participant of `keystore`'s enclave `name` ("" = none: the plain loopback profile).
  static dds::ParticipantOptions options(const std::string& keystore, const std::string& name,
                                         std::shared_ptr<WireCapture> capture = nullptr) {
    dds::ParticipantOptions o;
    o.profile_file = loopbackProfile();
    o.domain_id = serviceTestDomain();
    o.name = "security_" + (name.empty() ? std::string("plain") : name);
    const std::string profile = name.empty() ? "" : enclaveProfile(*tmp_ / keystore, name);
    o.adjust_qos = [profile, capture](fdds::DomainParticipantQos& qos) {
      if (!profile.empty()) useSecurityOf(profile, qos);
      if (capture) captureWire(qos, capture);
    };
    return o;
  }

  /// Sends 5 samples from `tx` to `rx` on kTopic; the samples `rx` received.
  static std::vector<lanegeo_msgs::msg::LaneMarkingArray> sendFive(Participant& tx, Participant& rx) {
    auto& reader = rx.createReader(rx.topic<MarkingsType>(kTopic), dds::readerQos(Reliability::Reliable, 10));
    auto& writer = tx.createWriter(tx.topic<MarkingsType>(kTopic), dds::writerQos(Reliability::Reliable, 10));
    EXPECT_TRUE(dds::waitForMatch(writer, 1, kMatchTimeout));
    std::vector<lanegeo_msgs::msg::LaneMarkingArray> got;
    for (int seq = 0; seq < 5; ++seq) {
      auto msg = sample(seq);
      EXPECT_TRUE(writer.write(&msg));
    }
    for (int seq = 0; seq < 5; ++seq) {
      lanegeo_msgs::msg::LaneMarkingArray msg;
      if (!dds::takeOne(reader, msg, std::chrono::seconds(10))) break;
      got.push_back(msg);
    }
    return got;
  }

  static std::size_t patternsFound(const WireCapture& wire) {
    std::size_t found = 0;
    for (int k = 0; k < 40; ++k) {
      found += wire.contains(bytesOf(markX(k))) ? 1 : 0;
      found += wire.contains(bytesOf(markY(k))) ? 1 : 0;
    }
    return found;
  }

  static TempDir* tmp_;
};

TempDir* DdsSecurity::tmp_ = nullptr;

TEST_F(DdsSecurity, TheProfileTurnsOnThreePluginsWithTheEnclavesFiles) {
  const auto props = profileProperties(enclaveProfile(*tmp_ / "keystore", "vehicle"));
  std::map<std::string, std::string> p(props.begin(), props.end());
  EXPECT_EQ(p["dds.sec.auth.plugin"], "builtin.PKI-DH");
  EXPECT_EQ(p["dds.sec.access.plugin"], "builtin.Access-Permissions");
  EXPECT_EQ(p["dds.sec.crypto.plugin"], "builtin.AES-GCM-GMAC");
  const std::string dir = "file://" + *tmp_ / "keystore/enclaves/lanegeo/vehicle/";
  EXPECT_EQ(p["dds.sec.auth.builtin.PKI-DH.identity_certificate"], dir + "cert.pem");
  EXPECT_EQ(p["dds.sec.auth.builtin.PKI-DH.private_key"], dir + "key.pem");
  EXPECT_EQ(p["dds.sec.access.builtin.Access-Permissions.permissions"], dir + "permissions.p7s");
  EXPECT_EQ(props.size(), 9U);
}

// The control: without security the capture sees every coordinate in plain CDR.
TEST_F(DdsSecurity, WithoutSecurityTheCoordinatesAreOnTheWire) {
  auto wire = std::make_shared<WireCapture>();
  Participant rx(options("", ""));
  Participant tx(options("", "", wire));
  const auto got = sendFive(tx, rx);
  ASSERT_EQ(got.size(), 5U);
  EXPECT_EQ(patternsFound(*wire), 80U);
  EXPECT_TRUE(wire->contains(bytesOf(kFrameId)));
  EXPECT_TRUE(wire->contains(bytesOf(kTopic)));
  EXPECT_TRUE(wire->contains(bytesOf(MarkingsType().getName())));
}

TEST_F(DdsSecurity, AuthorisedSamplesArriveIntactAndAreEncryptedOnTheWire) {
  auto wire = std::make_shared<WireCapture>();
  Participant service(options("keystore", "service"));
  Participant vehicle(options("keystore", "vehicle", wire));
  const auto got = sendFive(vehicle, service);
  ASSERT_EQ(got.size(), 5U);
  for (const auto& msg : got) {
    EXPECT_EQ(msg.header().frame_id(), kFrameId);
    ASSERT_EQ(msg.markings().size(), 1U);
    ASSERT_EQ(msg.markings()[0].points().size(), 40U);
    for (int k = 0; k < 40; ++k) {
      EXPECT_EQ(msg.markings()[0].points()[static_cast<std::size_t>(k)].x(), markX(k));
      EXPECT_EQ(msg.markings()[0].points()[static_cast<std::size_t>(k)].y(), markY(k));
    }
  }
  EXPECT_GT(wire->datagrams(), 10U);
  EXPECT_EQ(patternsFound(*wire), 0U);
  EXPECT_FALSE(wire->contains(bytesOf(kFrameId)));
  // The endpoints' discovery is encrypted too: the type name travels only in it.
  EXPECT_FALSE(wire->contains(bytesOf(MarkingsType().getName())));
  // The topic names do appear: each participant's permissions document, its grants in
  // clear text (signed, not encrypted), is sent in the authentication handshake, as the
  // DDS Security specification has it.
  EXPECT_TRUE(wire->contains(bytesOf("<allow_rule>")));
}

TEST_F(DdsSecurity, ParticipantsWithoutCredentialsOrOfAnotherCaMatchNothing) {
  Participant service(options("keystore", "service"));
  Participant vehicle(options("keystore", "vehicle"));
  Participant plain(options("", ""));
  Participant rogue(options("rogue", "vehicle"));
  auto& service_reader =
      service.createReader(service.topic<MarkingsType>(kTopic), dds::readerQos(Reliability::Reliable, 10));
  auto& vehicle_writer =
      vehicle.createWriter(vehicle.topic<MarkingsType>(kTopic), dds::writerQos(Reliability::Reliable, 10));
  auto& plain_writer =
      plain.createWriter(plain.topic<MarkingsType>(kTopic), dds::writerQos(Reliability::Reliable, 10));
  auto& plain_reader =
      plain.createReader(plain.topic<MarkingsType>(kTopic), dds::readerQos(Reliability::Reliable, 10));
  auto& rogue_writer =
      rogue.createWriter(rogue.topic<MarkingsType>(kTopic), dds::writerQos(Reliability::Reliable, 10));
  ASSERT_TRUE(dds::waitForMatch(vehicle_writer, 1, kMatchTimeout));
  std::this_thread::sleep_for(kStrangerWait);
  fdds::SubscriptionMatchedStatus s;
  service_reader.get_subscription_matched_status(s);
  EXPECT_EQ(s.total_count, 1);  // the vehicle only
  fdds::PublicationMatchedStatus p;
  vehicle_writer.get_publication_matched_status(p);
  EXPECT_EQ(p.total_count, 1);  // the service only, not the plain reader
  plain_writer.get_publication_matched_status(p);
  EXPECT_EQ(p.total_count, 1);  // its own participant's reader only
  plain_reader.get_subscription_matched_status(s);
  EXPECT_EQ(s.total_count, 1);
  rogue_writer.get_publication_matched_status(p);
  EXPECT_EQ(p.total_count, 0);
}

// The service's own access control: a vehicle (real identity) with a grant it signed itself
// (the rogue CA as its permissions CA, so its own plugin accepts it) can create a load_map
// request writer, but the service validates the grant with the real CA and admits the
// participant to nothing: its request matches no reader, while the operator's does.
TEST_F(DdsSecurity, AGrantNotSignedByTheCaIsRefusedByTheService) {
  using LoadMapRequest = lanegeo_msgs::srv::LoadMap_RequestPubSubType;
  Participant service(options("keystore", "service"));
  auto& requests = service.createReader(service.topic<LoadMapRequest>("rq/load_mapRequest"), dds::serviceReaderQos());
  Participant op(options("keystore", "operator"));
  auto& op_writer = op.createWriter(op.topic<LoadMapRequest>("rq/load_mapRequest"), dds::serviceWriterQos());
  dds::ParticipantOptions forged = options("keystore", "vehicle");
  const auto vehicle_qos = forged.adjust_qos;
  const std::string rogue = *tmp_ / "rogue/enclaves/lanegeo/vehicle/";
  forged.adjust_qos = [vehicle_qos, rogue](fdds::DomainParticipantQos& qos) {
    vehicle_qos(qos);
    for (auto& p : qos.properties().properties()) {
      const std::string prefix = "dds.sec.access.builtin.Access-Permissions.";
      if (p.name() == prefix + "permissions_ca") p.value() = "file://" + rogue + "permissions_ca.cert.pem";
      if (p.name() == prefix + "governance") p.value() = "file://" + rogue + "governance.p7s";
      if (p.name() == prefix + "permissions") p.value() = "file://" + *tmp_ / "forged/permissions.p7s";
    }
  };
  Participant vehicle(forged);
  auto& forged_writer =
      vehicle.createWriter(vehicle.topic<LoadMapRequest>("rq/load_mapRequest"), dds::serviceWriterQos());
  ASSERT_TRUE(dds::waitForMatch(op_writer, 1, kMatchTimeout));
  std::this_thread::sleep_for(kStrangerWait);
  fdds::PublicationMatchedStatus p;
  forged_writer.get_publication_matched_status(p);
  EXPECT_EQ(p.total_count, 0);
  fdds::SubscriptionMatchedStatus s;
  requests.get_subscription_matched_status(s);
  EXPECT_EQ(s.total_count, 1);  // the operator only
}

TEST_F(DdsSecurity, AccessControlRefusesWhatAGrantLacks) {
  Participant vehicle(options("keystore", "vehicle"));
  using LoadMapRequest = lanegeo_msgs::srv::LoadMap_RequestPubSubType;
  using LoadMapReply = lanegeo_msgs::srv::LoadMap_ResponsePubSubType;
  EXPECT_THROW(vehicle.createWriter(vehicle.topic<LoadMapRequest>("rq/load_mapRequest"),
                                    dds::serviceWriterQos()),
               dds::DdsError);
  EXPECT_THROW(vehicle.createReader(vehicle.topic<LoadMapReply>("rr/load_mapReply"), dds::serviceReaderQos()),
               dds::DdsError);
  EXPECT_THROW(vehicle.createReader(vehicle.topic<MarkingsType>(kTopic), dds::laneMarkingsReaderQos()),
               dds::DdsError);  // may publish lane markings, not read them
  Participant op(options("keystore", "operator"));
  EXPECT_NO_THROW(op.createWriter(op.topic<LoadMapRequest>("rq/load_mapRequest"), dds::serviceWriterQos()));
  EXPECT_NO_THROW(op.createReader(op.topic<LoadMapReply>("rr/load_mapReply"), dds::serviceReaderQos()));
  EXPECT_NO_THROW(op.createWriter(op.topic<LoadMapRequest>("rq/car7/load_mapRequest"), dds::serviceWriterQos()));
  EXPECT_THROW(op.createWriter(op.topic<MarkingsType>(kTopic), dds::writerQos(Reliability::BestEffort, 5)),
               dds::DdsError);
}

}  // namespace
}  // namespace lanegeo::test
