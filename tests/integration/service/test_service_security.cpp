// lanegeo-service on the secure profile of its enclave (issue 12), with a keystore made by
// config/security/make-keystore.sh in a temporary directory: the vehicle identity replays a
// drive and gets its poses, the operator identity loads a map, the vehicle identity cannot
// call load_map, and a client without credentials (the plain loopback profile) finds nothing.
#include <gtest/gtest.h>

#include <regex>

#include "security_support.hpp"

namespace lanegeo::test {
namespace {

std::size_t posesReceived(const std::string& out) {
  std::smatch m;
  return std::regex_search(out, m, std::regex("received ([0-9]+) poses")) ? std::stoul(m[1]) : 0;
}

class SecureService : public ::testing::Test {
 protected:
  void SetUp() override {
    makeKeystore(tmp_ / "keystore", tmp_.path());
    ds_ = simulateServedDataset(tmp_, "rural", 5);
    service_ = std::make_unique<ServiceUnderTest>(tmp_ / "lanegeo.yaml", tmp_.path(), domain_,
                                                  std::vector<std::string>{"--dds-profile", profile("service")});
    ASSERT_TRUE(service_->started()) << service_->log();
  }
  void TearDown() override {
    if (service_) {
      EXPECT_EQ(service_->process().terminate(), std::optional<int>(0)) << service_->log();
    }
  }
  std::string profile(const std::string& enclave) const { return enclaveProfile(tmp_ / "keystore", enclave); }

  CommandResult replay(const std::string& dds_profile, std::size_t frames, int discovery_ms) {
    return runCommand({binDir() + "/lanegeo", "replay", ds_, "--rate", "max", "--max-frames",
                       std::to_string(frames), "--timeout-ms", "3000", "--discovery-timeout-ms",
                       std::to_string(discovery_ms), "--domain", std::to_string(domain_), "--dds-profile",
                       dds_profile},
                      tmp_.path(), std::chrono::seconds(90));
  }
  CommandResult loadMap(const std::string& dds_profile, int timeout_ms) {
    return runCommand({binDir() + "/lanegeo", "load-map", ds_ + "/map.osm", "--timeout-ms",
                       std::to_string(timeout_ms), "--domain", std::to_string(domain_), "--dds-profile",
                       dds_profile},
                      tmp_.path(), std::chrono::seconds(60));
  }

  TempDir tmp_;
  std::string ds_;
  std::uint32_t domain_ = serviceTestDomain();
  std::unique_ptr<ServiceUnderTest> service_;
};

TEST_F(SecureService, TheVehicleGetsPosesAndTheOperatorLoadsAMap) {
  const auto r = replay(profile("vehicle"), 30, 20000);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(posesReceived(r.out), 30U) << r.out << r.err;
  const auto op = loadMap(profile("operator"), 20000);
  EXPECT_EQ(op.exit_code, 0) << op.out << op.err;
  EXPECT_EQ(op.out.substr(0, op.out.find(':')), "SUCCESS") << op.out << op.err;
}

TEST_F(SecureService, TheVehicleMayNotCallLoadMap) {
  const auto r = loadMap(profile("vehicle"), 5000);
  EXPECT_NE(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(r.out.find("SUCCESS"), std::string::npos) << r.out;
  // Refused by its own access control plugin: the request writer is not created.
  EXPECT_NE(r.err.find("rq/load_mapRequest"), std::string::npos) << r.err;
}

TEST_F(SecureService, AClientWithoutCredentialsFindsNothing) {
  const auto r = replay(loopbackProfile(), 5, 3000);
  EXPECT_EQ(posesReceived(r.out), 0U) << r.out << r.err;
  const auto m = loadMap(loopbackProfile(), 3000);
  EXPECT_NE(m.exit_code, 0) << m.out << m.err;
  EXPECT_NE(m.err.find("no load_map service matched"), std::string::npos) << m.err;
}

}  // namespace
}  // namespace lanegeo::test
