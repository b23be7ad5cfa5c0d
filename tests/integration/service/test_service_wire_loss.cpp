// Issue 12, faults on the wire: a generated drive replayed to lanegeo-service through the
// client's fault-injecting transport (`lanegeo replay --drop-percent`), 0 / 10 / 25 / 50 % of
// the messages carrying input samples lost. The service publishes a pose for every frame it
// gets, counts the lost ones from the gaps DDS reports, and its accuracy degrades gracefully.
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <regex>

#include "lanegeo/eval/trajectory_errors.hpp"
#include "lanegeo/io/tum.hpp"
#include "service_test_support.hpp"

namespace lanegeo::test {
namespace {

std::size_t matchCount(const std::string& text, const std::string& pattern) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(pattern))) return 0;
  return std::stoul(m[1]);
}

struct LossRun {
  double percent = 0.0;
  std::size_t sent = 0, received = 0, lost = 0, processed = 0, dropped = 0, poses = 0;
  std::size_t odometry_sent = 0, odometry_received = 0, odometry_lost = 0;
  double ate_m = std::nan("");
};

/// One service, one replay at `percent` loss (4x real time), the service's counters after it.
LossRun replayWithLoss(const TempDir& tmp, const std::string& ds, double percent) {
  LossRun run;
  run.percent = percent;
  const std::uint32_t domain = serviceTestDomain();
  ServiceUnderTest service(tmp / "lanegeo.yaml", tmp.path(), domain);
  EXPECT_TRUE(service.started()) << service.log();
  if (!service.started()) return run;
  DiagnosticsMonitor monitor(domain);
  const std::string record = tmp / ("poses_" + std::to_string(static_cast<int>(percent)) + ".tum");
  const auto r = runCommand({binDir() + "/lanegeo", "replay", ds, "--rate", "4", "--drop-percent",
                             std::to_string(percent), "--drop-seed", "7", "--record", record,
                             "--timeout-ms", "3000", "--domain", std::to_string(domain),
                             "--dds-profile", loopbackProfile()},
                            tmp.path(), std::chrono::seconds(180));
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  run.sent = matchCount(r.out, "sent ([0-9]+) frames");
  run.poses = matchCount(r.out, "received ([0-9]+) poses");
  run.odometry_sent = matchCount(r.out, "\\(([0-9]+) odometry\\)");
  // The counters once every frame received is processed or dropped, and the poses the
  // client got are all counted (the monitor also returns older, queued samples).
  const std::size_t poses = run.poses;
  const auto d = monitor.waitFor(
      [poses](const auto& m) {
        return !m.empty() && counter(m, "frames_processed") >= poses &&
               counter(m, "frames_processed") + counter(m, "frames_dropped") == counter(m, "frames_received") &&
               counter(m, "queue_depth") == 0;
      },
      std::chrono::seconds(20));
  run.received = counter(d, "frames_received");
  run.lost = counter(d, "frames_lost_in_transit");
  run.processed = counter(d, "frames_processed");
  run.dropped = counter(d, "frames_dropped");
  run.odometry_received = counter(d, "odometry_received");
  run.odometry_lost = counter(d, "odometry_lost_in_transit");
  const auto errors = eval::evaluateTrajectory(io::readTum(record), io::readTum(ds + "/groundtruth.tum"));
  run.ate_m = errors.ate_rmse_m;
  EXPECT_EQ(service.process().terminate(), std::optional<int>(0)) << service.log();
  return run;
}

TEST(ServiceWireLoss, EveryFrameReceivedGetsItsPoseTheLostAreCountedAndAccuracyDegradesGracefully) {
  TempDir tmp;
  const std::string ds = simulateServedDataset(tmp, "rural", 3);
  std::vector<LossRun> runs;
  for (const double percent : {0.0, 10.0, 25.0, 50.0}) runs.push_back(replayWithLoss(tmp, ds, percent));

  std::cout << "loss %  frames sent  received  lost(counted)  processed  dropped  poses  odometry rx/lost  ATE m\n";
  for (const auto& r : runs) {
    std::cout << std::setw(6) << r.percent << std::setw(13) << r.sent << std::setw(10) << r.received
              << std::setw(15) << r.lost << std::setw(11) << r.processed << std::setw(9) << r.dropped
              << std::setw(7) << r.poses << std::setw(10) << r.odometry_received << "/" << r.odometry_lost
              << std::setw(9) << std::fixed << std::setprecision(3) << r.ate_m << "\n";
  }
  for (const auto& r : runs) {
    SCOPED_TRACE("loss " + std::to_string(r.percent) + " %");
    ASSERT_GT(r.sent, 400U);
    // The service publishes for every frame it gets: processed + dropped = received, and
    // the client has a pose for every processed frame.
    EXPECT_EQ(r.processed + r.dropped, r.received);
    EXPECT_EQ(r.poses, r.processed);
    // The share received: (1 - p) of the frames sent within 5 sigma of a binomial draw.
    const double p = r.percent / 100.0;
    const double n = static_cast<double>(r.sent);
    EXPECT_NEAR(static_cast<double>(r.received), (1.0 - p) * n, 5.0 * std::sqrt(n * p * (1.0 - p)) + 1.0);
    // Counted losses: every frame lost between the first and the last one received; a
    // run of losses at the very start or end of the drive cannot be seen (at 50 %, a run
    // of 20 has probability 2e-6).
    EXPECT_LE(r.received + r.lost, r.sent);
    EXPECT_GE(r.received + r.lost + 20, r.sent);
    ASSERT_GT(r.odometry_sent, 400U);
    EXPECT_LE(r.odometry_received + r.odometry_lost, r.odometry_sent);
    EXPECT_GE(r.odometry_received + r.odometry_lost + 20, r.odometry_sent);
  }
  EXPECT_EQ(runs[0].lost, 0U);
  EXPECT_EQ(runs[0].received, runs[0].sent);
  // Accuracy: the full method's bound without loss (0.10 m, tests/integration/offline), the
  // issue's aim at 25 % loss (0.15 m), and graceful at 50 %: the poses stay on the road.
  EXPECT_LE(runs[0].ate_m, 0.10);
  EXPECT_LE(runs[1].ate_m, 0.15);
  EXPECT_LE(runs[2].ate_m, 0.15);
  EXPECT_LE(runs[3].ate_m, 0.50);
}

}  // namespace
}  // namespace lanegeo::test
