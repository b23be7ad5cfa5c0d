// lanegeo-service as a subprocess on the loopback profile: a simulated drive replayed over
// DDS gives the trajectory of the offline `lanegeo run`, every frame is accounted for, and
// SIGTERM during a replay is a clean exit that leaves no shared-memory files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <set>
#include <thread>

#include "lanegeo/io/tum.hpp"
#include "service_test_support.hpp"

namespace lanegeo::test {
namespace {

namespace fs = std::filesystem;

std::size_t lineCount(const std::string& path) {
  std::ifstream in(path);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line) && n < 10000000;) n += !line.empty();
  return n;
}

std::vector<std::string> clientArgs(std::uint32_t domain) {
  return {"--domain", std::to_string(domain), "--dds-profile", loopbackProfile()};
}

std::size_t sentFrames(const std::string& replay_output) {
  std::smatch m;
  if (!std::regex_search(replay_output, m, std::regex("sent ([0-9]+) frames"))) return 0;
  return std::stoul(m[1]);
}

std::set<std::string> shmFiles() {
  std::set<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/dev/shm", ec)) {
    const std::string name = e.path().filename().string();
    if (name.find("fastrtps") != std::string::npos || name.find("fast_datasharing") != std::string::npos ||
        name.find("fastdds") != std::string::npos) {
      out.insert(name);
    }
  }
  return out;
}

TEST(ServiceReplay, SameTrajectoryAsOfflineRunAndEveryFrameAccountedFor) {
  TempDir tmp;
  const std::string ds = simulateServedDataset(tmp, "rural", 3);
  // Wall-clock safety nets off for the service and `lanegeo run` alike, so the comparison
  // does not depend on the machine's load (under load 7-12 they cut solves short: 0.17 m
  // and 0.45 m apart in two runs on the shared 2-core machine).
  appendNoTimeBudgets(tmp / "lanegeo.yaml");
  const std::uint32_t domain = serviceTestDomain();
  ServiceUnderTest service(tmp / "lanegeo.yaml", tmp.path(), domain);
  ASSERT_TRUE(service.started()) << service.log();

  std::vector<std::string> replay = {binDir() + "/lanegeo", "replay", ds, "--rate", "max",
                                     "--record", tmp / "dds.tum", "--timeout-ms", "5000"};
  for (const auto& a : clientArgs(domain)) replay.push_back(a);
  const auto r = runCommand(replay, tmp.path(), std::chrono::seconds(180));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto offline = runCommand({binDir() + "/lanegeo", "run", ds, "--config", tmp / "lanegeo.yaml", "--out", tmp / "run"},
                                  tmp.path(), std::chrono::seconds(180));
  ASSERT_EQ(offline.exit_code, 0) << offline.out << offline.err;

  const std::size_t frames = lineCount(ds + "/detections.jsonl");
  ASSERT_GT(frames, 100U);
  EXPECT_EQ(sentFrames(r.out), frames) << r.out;
  // Every frame is accounted for: received = sent, processed + dropped = received.
  const auto d = waitForDiagnostics(
      domain,
      [frames](const auto& m) {
        return counter(m, "frames_processed") + counter(m, "frames_dropped") >= frames;
      },
      std::chrono::seconds(10));
  EXPECT_EQ(counter(d, "frames_received"), frames);
  EXPECT_EQ(counter(d, "frames_processed") + counter(d, "frames_dropped"), frames);
  std::uint64_t by_reason = 0;
  for (const auto& [k, v] : d) {
    if (k.rfind("dropped_", 0) == 0) by_reason += std::stoull(v);
  }
  EXPECT_EQ(by_reason, counter(d, "frames_dropped"));

  const auto dds_poses = io::readTum(tmp / "dds.tum");
  const auto run_poses = io::readTum(tmp / "run/estimate.tum");
  EXPECT_EQ(counter(d, "frames_dropped"), 0U) << "1 mm equality holds for a replay without drops";
  EXPECT_EQ(dds_poses.size(), run_poses.size());
  std::size_t matched = 0;
  const double worst = maxPositionDifference(dds_poses, run_poses, &matched);
  std::cout << "replay vs run: " << matched << " poses, largest difference " << worst << " m\n";
  EXPECT_EQ(matched, run_poses.size());
  EXPECT_LE(worst, 1e-3) << "largest |p_dds - p_run| over " << matched << " poses";
  EXPECT_EQ(service.process().terminate(), std::optional<int>(0)) << service.log();
}

TEST(ServiceReplay, SigtermDuringReplayIsCleanAndLeavesNoSharedMemory) {
  TempDir tmp;
  const std::string ds = simulateServedDataset(tmp, "rural", 4);
  const std::set<std::string> shm_before = shmFiles();
  const std::uint32_t domain = serviceTestDomain();
  ServiceUnderTest service(tmp / "lanegeo.yaml", tmp.path(), domain);
  ASSERT_TRUE(service.started()) << service.log();
  std::vector<std::string> replay = {binDir() + "/lanegeo", "replay", ds, "--rate", "1",
                                     "--timeout-ms", "500"};
  for (const auto& a : clientArgs(domain)) replay.push_back(a);
  ChildProcess client(replay, tmp / "replay.out", tmp / "replay.err");
  // Frames are flowing: the service has processed some.
  const auto d = waitForDiagnostics(
      domain, [](const auto& m) { return counter(m, "frames_processed") >= 5; },
      std::chrono::seconds(20));
  ASSERT_GE(counter(d, "frames_processed"), 5U) << service.log();

  const auto code = service.process().terminate(std::chrono::seconds(10));
  EXPECT_EQ(code, std::optional<int>(0)) << service.log();
  EXPECT_NE(service.log().find("SIGTERM"), std::string::npos) << service.log();
  client.terminate(std::chrono::seconds(5));
  std::set<std::string> leftover;
  for (const auto& f : shmFiles()) {
    if (shm_before.count(f) == 0) leftover.insert(f);
  }
  EXPECT_TRUE(leftover.empty()) << "new /dev/shm file " << *leftover.begin();
}

}  // namespace
}  // namespace lanegeo::test
