// The fleet's session scheduler without DDS: one vehicle's frames in order and never two at
// once, vehicles served in turn (one frame per turn), drop-oldest counted per vehicle, and
// removal (retirement) of a vehicle.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <thread>
#include <map>
#include <mutex>
#include <vector>

#include "lanegeo/service/session_scheduler.hpp"

namespace {

using lanegeo::service::QueuedFrame;
using lanegeo::service::SessionScheduler;

QueuedFrame frameAt(double stamp) {
  QueuedFrame f;
  f.frame.stamp = stamp;
  return f;
}

/// What the workers ran, in the order they started it.
struct Log {
  std::mutex mutex;
  std::vector<std::pair<std::string, double>> runs;
  void add(const std::string& v, double s) {
    std::lock_guard<std::mutex> lock(mutex);
    runs.emplace_back(v, s);
  }
};

TEST(SessionScheduler, RunsEachVehiclesFramesInOrderAndNeverTwoAtOnce) {
  Log log;
  std::map<std::string, std::atomic<int>> in_flight;
  for (int v = 0; v < 6; ++v) in_flight["car" + std::to_string(v)] = 0;
  std::atomic<int> overlaps{0};
  SessionScheduler s(4, 100, [&](const std::string& v, QueuedFrame&& f) {
    if (in_flight.at(v).fetch_add(1) != 0) overlaps++;
    log.add(v, f.frame.stamp);
    std::this_thread::yield();
    in_flight.at(v).fetch_sub(1);
  });
  s.start();
  for (int i = 0; i < 50; ++i) {
    for (int v = 0; v < 6; ++v) EXPECT_FALSE(s.push("car" + std::to_string(v), frameAt(i)));
  }
  s.stop();  // drains
  EXPECT_EQ(overlaps, 0);
  std::map<std::string, std::vector<double>> per_vehicle;
  for (const auto& [v, stamp] : log.runs) per_vehicle[v].push_back(stamp);
  ASSERT_EQ(per_vehicle.size(), 6U);
  for (const auto& [v, stamps] : per_vehicle) {
    ASSERT_EQ(stamps.size(), 50U) << v;
    for (std::size_t i = 0; i < stamps.size(); ++i) EXPECT_EQ(stamps[i], static_cast<double>(i)) << v;
  }
}

TEST(SessionScheduler, ServesVehiclesInTurnOneFrameEach) {
  Log log;
  SessionScheduler s(1, 100, [&](const std::string& v, QueuedFrame&& f) { log.add(v, f.frame.stamp); });
  // Queued before the single worker starts: A has 4 frames, B 2, C 1.
  for (int i = 0; i < 4; ++i) s.push("A", frameAt(i));
  for (int i = 0; i < 2; ++i) s.push("B", frameAt(i));
  s.push("C", frameAt(0));
  s.start();
  s.stop();
  const std::vector<std::pair<std::string, double>> expected = {
      {"A", 0}, {"B", 0}, {"C", 0}, {"A", 1}, {"B", 1}, {"A", 2}, {"A", 3}};
  EXPECT_EQ(log.runs, expected);
}

TEST(SessionScheduler, AFullQueueDropsItsOwnOldestFrame) {
  Log log;
  SessionScheduler s(1, 3, [&](const std::string& v, QueuedFrame&& f) { log.add(v, f.frame.stamp); });
  std::size_t flood_drops = 0;
  for (int i = 0; i < 8; ++i) flood_drops += s.push("flood", frameAt(i)) ? 1 : 0;
  for (int i = 0; i < 2; ++i) EXPECT_FALSE(s.push("calm", frameAt(i)));
  EXPECT_EQ(flood_drops, 5U);
  EXPECT_EQ(s.dropped("flood"), 5U);
  EXPECT_EQ(s.dropped("calm"), 0U);
  EXPECT_EQ(s.queued("flood"), 3U);
  s.start();
  s.stop();
  // The three newest frames of the flooder survive; the calm vehicle loses nothing.
  const std::vector<std::pair<std::string, double>> expected = {
      {"flood", 5}, {"calm", 0}, {"flood", 6}, {"calm", 1}, {"flood", 7}};
  EXPECT_EQ(log.runs, expected);
}

TEST(SessionScheduler, RemoveWaitsForTheRunningFrameAndDiscardsTheQueued) {
  std::mutex gate_mutex;
  std::condition_variable gate_cv;
  bool started = false, release = false;
  std::atomic<bool> removed{false};
  Log log;
  SessionScheduler s(1, 10, [&](const std::string& v, QueuedFrame&& f) {
    log.add(v, f.frame.stamp);
    if (v == "other") {  // runs after "old" frame 0: hold the worker until the removal is done
      for (int i = 0; i < 10'000'000 && !removed; ++i) std::this_thread::yield();
      return;
    }
    std::unique_lock<std::mutex> lock(gate_mutex);
    started = true;
    gate_cv.notify_all();
    gate_cv.wait(lock, [&] { return release; });
  });
  for (int i = 0; i < 3; ++i) s.push("old", frameAt(i));
  s.push("other", frameAt(0));
  s.start();
  {
    std::unique_lock<std::mutex> lock(gate_mutex);
    gate_cv.wait(lock, [&] { return started; });  // "old" frame 0 is running
  }
  std::size_t discarded = 99;
  std::thread remover([&] {
    discarded = s.remove("old");
    removed = true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_FALSE(removed);  // still waiting for the running frame
  {
    std::lock_guard<std::mutex> lock(gate_mutex);
    release = true;
  }
  gate_cv.notify_all();
  remover.join();
  s.stop();
  EXPECT_EQ(discarded, 2U);
  EXPECT_EQ(s.queued("old"), 0U);
  EXPECT_EQ(s.dropped("old"), 0U);
  // Frames 1 and 2 of the removed vehicle never ran; the other vehicle's did.
  const std::vector<std::pair<std::string, double>> expected = {{"old", 0}, {"other", 0}};
  EXPECT_EQ(log.runs, expected);
}

// fleet.max_frame_rate_hz: a vehicle flooding frames starts them at most that often, and
// the other vehicles are not held back by it; stop() still runs every queued frame at once.
TEST(SessionScheduler, ARateCapHoldsAFloodingVehicleBackAndNotTheOthers) {
  using Clock = std::chrono::steady_clock;
  std::mutex mutex;
  std::vector<std::pair<std::string, Clock::time_point>> starts;
  SessionScheduler s(
      1, 100,
      [&](const std::string& v, QueuedFrame&&) {
        std::lock_guard<std::mutex> lock(mutex);
        starts.emplace_back(v, Clock::now());
      },
      20.0);  // 50 ms between one vehicle's frames
  s.start();
  for (int i = 0; i < 6; ++i) s.push("flood", frameAt(i));
  s.push("good", frameAt(0));
  const auto deadline = Clock::now() + std::chrono::seconds(10);
  while (Clock::now() < deadline) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (starts.size() == 7) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  s.stop();
  ASSERT_EQ(starts.size(), 7U);
  std::vector<Clock::time_point> flood;
  std::size_t good_at = 0;
  for (std::size_t k = 0; k < starts.size(); ++k) {
    if (starts[k].first == "flood") flood.push_back(starts[k].second);
    else good_at = k;
  }
  ASSERT_EQ(flood.size(), 6U);
  for (std::size_t k = 1; k < flood.size(); ++k) {  // a loaded host can only lengthen them
    EXPECT_GE(flood[k] - flood[k - 1], std::chrono::milliseconds(50)) << "flood frame " << k;
  }
  EXPECT_LE(good_at, 2U) << "the good vehicle waited behind the flood's cap";

  // stop() drains at once: the cap does not delay shutdown's frames.
  std::atomic<int> ran{0};
  SessionScheduler t(1, 100, [&](const std::string&, QueuedFrame&&) { ran++; }, 0.001);  // one per 1000 s
  t.start();
  for (int i = 0; i < 5; ++i) t.push("flood", frameAt(i));
  t.stop();
  EXPECT_EQ(ran, 5);
}

TEST(SessionScheduler, ZeroWorkersMeansOnePerHardwareThread) {
  SessionScheduler s(0, 1, [](const std::string&, QueuedFrame&&) {});
  EXPECT_EQ(s.workerCount(), std::max<std::size_t>(1, std::thread::hardware_concurrency()));
}

}  // namespace
