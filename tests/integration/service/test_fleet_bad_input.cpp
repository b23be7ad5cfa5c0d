// Issue 11, bad input per vehicle: one `lanegeo-service --fleet` shard (2 workers, loopback
// profile) serves four well-behaved vehicles (`lanegeo replay` of their drives at real time,
// /car1../car4), first alone, then beside bad ones (fleet_bad_vehicles.hpp):
//   /flood   parked, 1000 detection frames a second for 5 s (its odometry at 100 Hz);
//   /nan     a drive with every 3rd odometry pose NaN and NaN points in every 4th frame;
//   /car5    a drive whose whole clock is 1 h ahead (odometry and detections +3600 s);
//   /car6    a drive whose camera is 1 h ahead of its own odometry (detections +3600 s);
//   /ghostK  namespaces announced (a lane_markings writer each, never a sample), many more
//            than service.fleet.max_vehicles.
// The good vehicles lose no frame and their trajectories equal those of their run alone; the
// flooder's drops are counted against it only; the NaN samples are rejected and counted; the
// 1 h vehicle is served like any other; the camera-skewed one has every frame dropped as
// odometry_not_covered (at once, without holding a worker: test_fleet_service); the fleet
// serves at most max_vehicles and refuses each further namespace once.
#include <gtest/gtest.h>

#include <fstream>
#include <iostream>
#include <memory>
#include <regex>
#include <sstream>
#include <thread>

#include "fleet_bad_vehicles.hpp"
#include "lanegeo/io/tum.hpp"
#include "service_test_support.hpp"

namespace lanegeo::test {
namespace {

constexpr int kGood = 4;
constexpr int kFrames = 80;  // 8 s at 10 Hz per vehicle
constexpr std::size_t kMaxVehicles = 16;
constexpr int kGhosts = LANEGEO_FLEET_TEST_GHOSTS;
const std::vector<std::string> kBadVehicles = {"/flood", "/nan", "/car5", "/car6"};

std::string carName(int k) { return "car" + std::to_string(k); }

/// The service's config: 2 workers, every namespace admitted up to kMaxVehicles, nobody
/// retired during the test, the method's wall-clock safety nets off (the poses then do not
/// depend on the machine's load: test_fleet_replay). Reliable inputs, every vehicle's
/// writers reliable too: a frame the kernel drops under load is sent again, so the good
/// vehicles' trajectories can be compared pose by pose. With best-effort inputs (the
/// default), 2 of 4 runs lost 1-2 frames of each good vehicle to the flood before the
/// fleet's receive buffer was enlarged (fleet_node.cpp), 0 of 4 after; one run at load 11
/// lost 2 frames of one good vehicle alone, without any bad vehicle.
void writeFleetConfig(const TempDir& tmp, const std::string& map) {
  ServiceConfigSpec spec;
  spec.startup_map = map;
  spec.allowed_dirs = {tmp.path()};
  spec.extra_service_yaml = "  workers: 2\n  input_reliability: reliable\n  fleet:\n    enabled: true\n    max_vehicles: " +
                            std::to_string(kMaxVehicles) + "\n    idle_timeout_s: 120\n";
  writeServiceConfig(tmp / "lanegeo.yaml", spec);
  appendNoTimeBudgets(tmp / "lanegeo.yaml");
}

/// "latency p50 X ms, p99 Y ms" of a `lanegeo replay` output (-1 when absent).
std::pair<double, double> replayLatency(const std::string& out) {
  std::smatch m;
  if (!std::regex_search(out, m, std::regex("latency p50 ([0-9.]+) ms, p99 ([0-9.]+) ms"))) return {-1, -1};
  return {std::stod(m[1]), std::stod(m[2])};
}

/// Resident memory of a process (MiB; 0 when unreadable).
double rssMiB(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  }
  return 0.0;
}

struct GoodRun {
  std::vector<std::vector<core::StampedPose>> poses;  // per good vehicle
  DiagnosticsByHardware diagnostics;                  // after every vehicle's last frame
  std::vector<std::pair<double, double>> latency;     // replay's p50, p99 per vehicle (ms)
};

bool allCounted(const DiagnosticsByHardware& d, int vehicles) {
  for (int k = 1; k <= vehicles; ++k) {
    const auto it = d.find("lanegeo/" + carName(k));
    if (it == d.end()) return false;
    if (counter(it->second, "frames_processed") + counter(it->second, "frames_dropped") <
        counter(it->second, "frames_received") || counter(it->second, "frames_received") < kFrames) return false;
  }
  return true;
}

/// Waits for the replays (good first) and reads their poses, latencies and diagnostics.
GoodRun finishRun(const TempDir& tmp, std::vector<std::unique_ptr<ChildProcess>>& replays, DiagnosticsMonitor& monitor,
                  ServiceUnderTest& service) {
  GoodRun run;
  for (int k = 1; k <= static_cast<int>(replays.size()); ++k) {
    auto& r = *replays[static_cast<std::size_t>(k - 1)];
    const auto code = r.wait(std::chrono::seconds(60));
    if (k <= kGood) {
      EXPECT_EQ(code, std::optional<int>(0)) << carName(k) << "\n" << r.readStdout() << r.readStderr() << service.log();
      run.poses.push_back(io::readTum(tmp / (carName(k) + ".tum")));
      run.latency.push_back(replayLatency(r.readStdout()));
    }
  }
  run.diagnostics = monitor.waitForEach([&](const auto& d) { return allCounted(d, kGood); }, std::chrono::seconds(15));
  return run;
}

TEST(FleetBadInput, BadVehiclesNeitherStarveNorStopTheGoodOnes) {
  TempDir tmp;
  std::vector<std::string> datasets = simulateFleetDatasets(tmp, kGood + 3, 0.1);
  // car5: the whole vehicle 1 h ahead; car6: its camera 1 h ahead of its odometry.
  writeShiftedDataset(datasets[4], tmp / "car5-clock", 3600.0, 3600.0);
  writeShiftedDataset(datasets[5], tmp / "car6-camera", 0.0, 3600.0);
  const std::string nan_drive = datasets[6];
  datasets[4] = tmp / "car5-clock";
  datasets[5] = tmp / "car6-camera";
  datasets.resize(6);
  writeFleetConfig(tmp, datasets[0] + "/map.osm");
  const std::uint32_t domain = serviceTestDomain();
  FleetReplays replay;
  replay.frames = kFrames;
  replay.discovery_timeout_ms = 30000;
  replay.reliability = "reliable";

  // (a) The good vehicles alone.
  GoodRun alone;
  {
    DiagnosticsMonitor monitor(domain);
    ServiceUnderTest service(tmp / "lanegeo.yaml", tmp.path(), domain);
    ASSERT_TRUE(service.started()) << service.log();
    auto replays = startFleetReplays(tmp, {datasets.begin(), datasets.begin() + kGood}, domain, replay);
    alone = finishRun(tmp, replays, monitor, service);
    EXPECT_EQ(service.process().terminate(), std::optional<int>(0)) << service.log();
  }

  // (b) The same beside the bad vehicles and a flood of namespaces.
  DiagnosticsMonitor monitor(domain);
  ServiceUnderTest service(tmp / "lanegeo.yaml", tmp.path(), domain);
  ASSERT_TRUE(service.started()) << service.log();
  BadVehicles bad(domain, dds::Reliability::Reliable);
  auto replays = startFleetReplays(tmp, datasets, domain, replay);
  bad.startFlooder(datasets[0], "flood", std::chrono::seconds(1), 1000.0, std::chrono::seconds(5));
  bad.startNanVehicle(nan_drive, "nan", kFrames);
  // Every good and bad vehicle admitted, then the namespaces announced while they drive.
  const auto admitted = monitor.waitFor([](const auto& m) { return counter(m, "vehicles") >= kGood + 4; },
                                        std::chrono::seconds(30));
  EXPECT_GE(counter(admitted, "vehicles"), static_cast<std::uint64_t>(kGood + 4)) << service.log();
  const double rss_before = rssMiB(service.process().pid());
  const auto announce_start = std::chrono::steady_clock::now();
  const GhostAnnouncer ghosts(domain, "ghost", kGhosts);
  const double announce_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - announce_start).count();
  GoodRun beside = finishRun(tmp, replays, monitor, service);
  const BadVehicleCounts sent = bad.join();
  EXPECT_TRUE(sent.errors.empty()) << sent.errors;
  // The flood of namespaces seen: the refusals reach what is beyond the limit.
  const std::uint64_t beyond = static_cast<std::uint64_t>(kGhosts) + kGood + 4 - kMaxVehicles;
  const auto fleet = monitor.waitForEach(
      [&](const auto& d) { return d.count("lanegeo") && counter(d.at("lanegeo"), "vehicles_refused") >= beyond; },
      std::chrono::seconds(30));
  const double rss_after = rssMiB(service.process().pid());
  ASSERT_TRUE(fleet.count("lanegeo")) << "no fleet status";
  const auto& summary = fleet.at("lanegeo");
  std::cout << "namespaces: " << kGhosts << " announced in " << announce_s << " s; served " << counter(summary, "vehicles")
            << " (max_vehicles " << kMaxVehicles << "), refused " << counter(summary, "vehicles_refused")
            << "; service RSS " << rss_before << " -> " << rss_after << " MiB\n";

  // The fleet is bounded: max_vehicles served, the rest refused (counted), still running.
  EXPECT_EQ(counter(summary, "vehicles"), kMaxVehicles);
  EXPECT_EQ(counter(summary, "vehicles_refused"), beyond);  // each namespace refused once
  EXPECT_TRUE(service.process().running()) << service.log();
  // Memory: at most max_vehicles sessions (<= 5 MiB each, README), and what Fast DDS keeps per
  // writer discovered (~2 KiB measured; bounded here at 8 KiB per namespace announced).
  EXPECT_LE(rss_after - rss_before, 5.0 * kMaxVehicles + 8.0 / 1024.0 * kGhosts);

  // The good vehicles: every frame processed, none dropped, with and without the bad ones,
  // and the same trajectory (1 mm: TUM precision) -- nothing of the bad vehicles reached them.
  for (int k = 1; k <= kGood; ++k) {
    const std::string car = carName(k);
    SCOPED_TRACE(car);
    const auto& a = alone.diagnostics["lanegeo/" + car];
    const auto& b = beside.diagnostics["lanegeo/" + car];
    for (const auto* d : {&a, &b}) {
      EXPECT_EQ(counter(*d, "frames_received") + counter(*d, "frames_lost_in_transit"), static_cast<std::uint64_t>(kFrames));
      EXPECT_EQ(counter(*d, "frames_dropped"), 0U);
      EXPECT_EQ(counter(*d, "frames_processed"), counter(*d, "frames_received"));
    }
    const auto& pa = alone.poses[static_cast<std::size_t>(k - 1)];
    const auto& pb = beside.poses[static_cast<std::size_t>(k - 1)];
    EXPECT_EQ(pb.size(), pa.size());
    std::size_t matched = 0;
    EXPECT_LE(maxPositionDifference(pb, pa, &matched), 1e-3);
    EXPECT_EQ(matched, pa.size());
    const auto la = alone.latency[static_cast<std::size_t>(k - 1)], lb = beside.latency[static_cast<std::size_t>(k - 1)];
    std::cout << car << ": " << pa.size() << " / " << pb.size() << " poses; alone: dropped " << counter(a, "frames_dropped")
              << ", lost in transit " << counter(a, "frames_lost_in_transit") << ", latency p50 " << la.first << " p99 "
              << la.second << " ms (service p99 " << a.at("latency_p99_ms") << "); beside the bad ones: dropped "
              << counter(b, "frames_dropped") << ", lost in transit " << counter(b, "frames_lost_in_transit")
              << ", latency p50 " << lb.first << " p99 " << lb.second << " ms (service p99 " << b.at("latency_p99_ms")
              << ")\n";
  }

  // The flooder's drops are its own (the good vehicles dropped none, above).
  const auto& flood = fleet.at("lanegeo/flood");
  std::cout << "flood: sent " << sent.flood_frames << " frames, received " << counter(flood, "frames_received")
            << ", processed " << counter(flood, "frames_processed") << ", dropped (queue overflow) "
            << counter(flood, "dropped_queue_overflow") << ", lost in transit " << counter(flood, "frames_lost_in_transit")
            << "\n";
  // Its frames lost on the way are counted as far as DDS tells (a gap before a later sample):
  // the last ones lost, or ones overwritten in the reader's history before the listener
  // took them, are not (0-10 of 5000 in the runs so far).
  EXPECT_LE(counter(flood, "frames_received") + counter(flood, "frames_lost_in_transit"), sent.flood_frames);
  EXPECT_GE(counter(flood, "frames_received") + counter(flood, "frames_lost_in_transit"), sent.flood_frames * 99 / 100);
  EXPECT_GE(counter(flood, "dropped_queue_overflow"), 1U);
  // fleet.max_frame_rate_hz (50): its frames start >= 20 ms apart, so over its 5 s at most
  // 250, and the 10 left in its queue after (a loaded host only lowers this).
  EXPECT_LE(counter(flood, "frames_processed"), 50U * 5U + 10U + 1U);
  EXPECT_EQ(counter(flood, "frames_processed") + counter(flood, "frames_dropped"), counter(flood, "frames_received"));

  // The NaN vehicle: every NaN pose and point rejected and counted; its other frames served.
  const auto& nan = fleet.at("lanegeo/nan");
  std::cout << "nan: " << counter(nan, "odometry_rejected_nonfinite") << " of " << sent.nan_odometry
            << " NaN odometry poses rejected, " << counter(nan, "detection_points_rejected_nonfinite") << " of "
            << sent.nan_points << " NaN points; " << counter(nan, "frames_processed") << " of " << sent.nan_frames
            << " frames processed\n";
  EXPECT_LE(counter(nan, "odometry_rejected_nonfinite"), sent.nan_odometry);
  EXPECT_GE(counter(nan, "odometry_rejected_nonfinite") + counter(nan, "odometry_lost_in_transit"), sent.nan_odometry);
  EXPECT_LE(counter(nan, "detection_points_rejected_nonfinite"), sent.nan_points);
  EXPECT_GE(counter(nan, "detection_points_rejected_nonfinite") + 8 * counter(nan, "frames_lost_in_transit"),
            sent.nan_points);
  EXPECT_EQ(counter(nan, "frames_processed") + counter(nan, "frames_lost_in_transit"), sent.nan_frames);

  // The vehicle 1 h ahead: served as it would be with its clock right -- the poses of the
  // offline run of its (shifted) dataset.
  const auto& clock = fleet.at("lanegeo/car5");
  EXPECT_EQ(counter(clock, "frames_dropped"), 0U);
  const auto offline = runCommand({binDir() + "/lanegeo", "run", datasets[4], "--config", tmp / "lanegeo.yaml", "--out",
                                   tmp / "run-car5"}, tmp.path(), std::chrono::seconds(60));
  ASSERT_EQ(offline.exit_code, 0) << offline.out << offline.err;
  const auto clock_poses = io::readTum(tmp / "car5.tum");
  std::size_t matched = 0;
  EXPECT_LE(maxPositionDifference(clock_poses, io::readTum(tmp / "run-car5/estimate.tum"), &matched), 1e-3);
  EXPECT_EQ(matched, clock_poses.size());
  EXPECT_GE(clock_poses.size(), static_cast<std::size_t>(kFrames) - counter(clock, "frames_lost_in_transit"));

  // The camera 1 h ahead of the odometry: no frame of it has a prior, each dropped at once.
  const auto& skew = fleet.at("lanegeo/car6");
  EXPECT_EQ(counter(skew, "dropped_odometry_not_covered") + counter(skew, "frames_lost_in_transit"),
            static_cast<std::uint64_t>(kFrames));
  EXPECT_EQ(counter(skew, "frames_processed"), 0U);
  EXPECT_EQ(service.process().terminate(), std::optional<int>(0)) << service.log();
}

}  // namespace
}  // namespace lanegeo::test
