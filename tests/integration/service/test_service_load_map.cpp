// lanegeo-service's load_map request-reply through `lanegeo load-map`: success with the
// map's own counts, each failure code, the old map serving after a failure, and a map
// swap in the middle of a replay.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "lanegeo/io/map_loader.hpp"
#include "service_test_support.hpp"

namespace lanegeo::test {
namespace {

namespace fs = std::filesystem;

class LoadMap : public ::testing::Test {
 protected:
  void SetUp() override {
    simulateDataset("rural", 5, tmp_ / "ds");
    fs::create_directories(tmp_ / "maps");
    fs::create_directories(tmp_ / "outside");
    fs::copy_file(tmp_ / "ds/map.osm", tmp_ / "maps/good.osm");
    fs::copy_file(tmp_ / "ds/map.osm", tmp_ / "maps/good2.osm");
    fs::copy_file(tmp_ / "ds/map.osm", tmp_ / "outside/good.osm");
    fs::create_symlink(tmp_ / "outside/good.osm", tmp_ / "maps/link.osm");
    std::ofstream(tmp_ / "maps/bad.osm") << "<?xml version=\"1.0\"?>\n<osm version=\"0.6\">\n<node id=\"1\" lat=";
    // Larger than maps.max_file_mb (8 MB; the good map is ~2 MB) but otherwise harmless.
    std::ofstream big(tmp_ / "maps/big.osm");
    const std::string comment(1000, 'x');
    big << "<?xml version=\"1.0\"?>\n<osm version=\"0.6\">\n";
    for (int i = 0; i < 9000; ++i) big << "<!-- " << comment << " -->\n";
    big << "</osm>\n";
    big.close();
    ServiceConfigSpec spec;
    spec.allowed_dirs = {tmp_ / "maps"};
    spec.max_file_mb = 8.0;
    writeServiceConfig(tmp_ / "lanegeo.yaml", spec);
    service_ = std::make_unique<ServiceUnderTest>(tmp_ / "lanegeo.yaml", tmp_.path(), domain_);
    ASSERT_TRUE(service_->started()) << service_->log();
  }
  void TearDown() override {
    if (service_) {
      EXPECT_EQ(service_->process().terminate(), std::optional<int>(0)) << service_->log();
    }
  }

  CommandResult loadMap(const std::string& url) {
    return runCommand({binDir() + "/lanegeo", "load-map", url, "--timeout-ms", "15000", "--domain",
                       std::to_string(domain_), "--dds-profile", loopbackProfile()},
                      tmp_.path(), std::chrono::seconds(30));
  }
  std::vector<std::string> replayArgs(const std::string& rate, std::size_t frames) {
    return {binDir() + "/lanegeo", "replay", tmp_ / "ds", "--rate", rate, "--max-frames",
            std::to_string(frames), "--timeout-ms", "3000", "--domain", std::to_string(domain_),
            "--dds-profile", loopbackProfile()};
  }

  TempDir tmp_;
  std::uint32_t domain_ = serviceTestDomain();
  std::unique_ptr<ServiceUnderTest> service_;
};

std::string firstWord(const std::string& s) { return s.substr(0, s.find(':')); }

std::size_t posesReceived(const std::string& out) {
  std::smatch m;
  return std::regex_search(out, m, std::regex("received ([0-9]+) poses")) ? std::stoul(m[1]) : 0;
}

TEST_F(LoadMap, SuccessReportsTheMapsOwnCounts) {
  const auto r = loadMap(tmp_ / "maps/good.osm");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(firstWord(r.out), "SUCCESS") << r.out;
  io::MapLoadOptions o;
  o.projection = {io::Projection::Type::Local, {49.0, 8.4}};
  const io::MapData map = io::loadMap(tmp_ / "maps/good.osm", o);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex("markings ([0-9]+), length ([0-9.]+) m")));
  EXPECT_EQ(std::stoul(m[1]), map.markings.size());
  EXPECT_GT(std::stod(m[2]), 100.0);
  // file:// URLs name the same file.
  const auto url = loadMap("file://" + tmp_ / "maps/good2.osm");
  EXPECT_EQ(firstWord(url.out), "SUCCESS") << url.out << url.err;
}

TEST_F(LoadMap, EachFailureCodeAndTheOldMapKeepsServing) {
  ASSERT_EQ(loadMap(tmp_ / "maps/good.osm").exit_code, 0);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {tmp_ / "maps/missing.osm", "MAP_DOES_NOT_EXIST"},
      {tmp_ / "maps/bad.osm", "INVALID_MAP_DATA"},
      {tmp_ / "maps/../outside/good.osm", "PERMISSION_DENIED"},
      {tmp_ / "maps/link.osm", "PERMISSION_DENIED"},
      {tmp_ / "maps/big.osm", "PERMISSION_DENIED"},
  };
  for (const auto& [url, code] : cases) {
    const auto r = loadMap(url);
    EXPECT_EQ(r.exit_code, 1) << url << ": " << r.out << r.err;
    EXPECT_EQ(firstWord(r.out), code) << url << ": " << r.out << r.err;
  }
  const auto d = waitForDiagnostics(
      domain_, [](const auto& m) { return counter(m, "map_requests_failed") >= 5; },
      std::chrono::seconds(10));
  EXPECT_EQ(counter(d, "map_requests"), 6U);
  EXPECT_EQ(counter(d, "map_requests_failed"), 5U);
  EXPECT_EQ(d.at("map_path"), tmp_ / "maps/good.osm");
  // The old map still localizes.
  const auto r = runCommand(replayArgs("max", 30), tmp_.path(), std::chrono::seconds(60));
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(posesReceived(r.out), 30U) << r.out;
}

TEST_F(LoadMap, SwapInTheMiddleOfAReplay) {
  ASSERT_EQ(loadMap(tmp_ / "maps/good.osm").exit_code, 0);
  const std::size_t frames = 80;  // 8 s at rate 1
  ChildProcess replay(replayArgs("1", frames), tmp_ / "replay.out", tmp_ / "replay.err");
  const auto mid = waitForDiagnostics(
      domain_, [](const auto& m) { return counter(m, "frames_processed") >= 20; },
      std::chrono::seconds(20));
  ASSERT_GE(counter(mid, "frames_processed"), 20U);
  const auto swap = loadMap(tmp_ / "maps/good2.osm");
  EXPECT_EQ(firstWord(swap.out), "SUCCESS") << swap.out << swap.err;
  const auto code = replay.wait(std::chrono::seconds(40));
  ASSERT_EQ(code, std::optional<int>(0)) << replay.readStdout() << replay.readStderr();
  EXPECT_EQ(posesReceived(replay.readStdout()), frames) << replay.readStdout();
  const auto d = waitForDiagnostics(
      domain_, [frames](const auto& m) { return counter(m, "frames_processed") >= frames; },
      std::chrono::seconds(10));
  EXPECT_EQ(counter(d, "frames_processed"), frames);
  EXPECT_EQ(counter(d, "frames_dropped"), 0U);
  EXPECT_EQ(d.at("map_path"), tmp_ / "maps/good2.osm");
}

}  // namespace
}  // namespace lanegeo::test
