// `lanegeo bench soak` in short (issue 12; the 24 h run is `make soak`): the rural drive of
// seed 3 (426 frames) looped to 1500 frames through a spawned lanegeo-service, closed loop.
// Each loop starts where the drive starts, so the prior jumps back ~1 km: the two frames
// before input.prior_jump_restart_frames (3) are dropped, the third restarts the track.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "service_test_support.hpp"

namespace lanegeo::test {
namespace {

TEST(BenchSoak, EveryFrameIsAccountedForAndRssIsSampledThroughout) {
  TempDir tmp;
  const std::string ds = simulateServedDataset(tmp, "rural", 3);
  const auto r = runCommand({binDir() + "/lanegeo", "bench", "soak", "--dataset", ds, "--frames", "1500",
                             "--sample-frames", "250", "--spawn-service", binDir() + "/lanegeo-service",
                             "--service-config", tmp / "lanegeo.yaml", "--domain",
                             std::to_string(serviceTestDomain()), "--dds-profile", loopbackProfile(), "--csv",
                             tmp / "soak.csv", "--svg", tmp / "soak.svg"},
                            tmp.path(), std::chrono::seconds(240));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("every frame accounted for: yes"), std::string::npos) << r.out;
  // Loops start at frames 0, 426, 852 and 1278: three restarts, two frames dropped each.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex("poses ([0-9]+), dropped by the service ([0-9]+)"))) << r.out;
  EXPECT_EQ(std::stoul(m[1]), 1494U);
  EXPECT_EQ(std::stoul(m[2]), 6U);
  std::ifstream csv(tmp / "soak.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "frames,wall_s,rss_mb,p50_ms,p99_ms");
  std::size_t rows = 0;
  for (; std::getline(csv, line) && rows < 100; ++rows) {
    std::istringstream in(line);
    std::size_t frames = 0;
    char comma = 0;
    double wall = 0.0, rss = 0.0;
    in >> frames >> comma >> wall >> comma >> rss;
    EXPECT_EQ(frames, 250U * (rows + 1));
    EXPECT_GT(rss, 10.0) << "the service's VmRSS (MB)";
  }
  EXPECT_EQ(rows, 6U);
  std::ifstream svg(tmp / "soak.svg");
  const std::string text((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  EXPECT_EQ(std::regex_search(text, std::regex("<polyline")), true);
  EXPECT_NE(text.find("service RSS (MB)"), std::string::npos);
}

}  // namespace
}  // namespace lanegeo::test
