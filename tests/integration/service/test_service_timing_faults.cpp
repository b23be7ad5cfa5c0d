// Issue 12, faults in time on lanegeo-service's inputs: detections before any odometry,
// odometry late or out of order, a burst of 1 000 stale frames, the clock jumping an hour
// forward and back. None stops the service; each is counted; tracking comes back.
#include <gtest/gtest.h>

#include <signal.h>

#include <cmath>
#include <iostream>
#include <map>
#include <thread>

#include "input_samples_fixture.hpp"
#include "lanegeo_msgs/msg/LocalizationStatus.h"

namespace lanegeo::test {
namespace {

using TimingFaults = InputSamplesTest;
constexpr std::uint8_t kTracking = lanegeo_msgs::msg::LocalizationStatus_Constants::TRACKING;

/// The position error of the service's pose of `frame` against the drive's ground truth
/// (NaN without that pose); `offset` is the stamp shift the frame was sent with.
double poseError(cli::ServiceLink& link, const std::vector<core::StampedPose>& truth,
                 const io::DetectionFrame& frame, double offset) {
  const std::int64_t key = cli::stampKey(frame.stamp + offset);
  for (const auto& e : link.poses().entries()) {
    if (e.stamp_key != key) continue;
    for (const auto& g : truth) {
      if (std::abs(g.stamp - frame.stamp) < 1e-3) {
        return std::hypot(e.msg.pose().pose().position().x() - g.pose.x,
                          e.msg.pose().pose().position().y() - g.pose.y);
      }
    }
  }
  return std::nan("");
}

/// The state of the status of the frame sent at stamp key `key` (255: none).
std::uint8_t stateOf(cli::ServiceLink& link, std::int64_t key) {
  for (const auto& e : link.status().entries()) {
    if (e.stamp_key == key) return e.msg.state();
  }
  return 255;
}

TEST_F(TimingFaults, DetectionsBeforeAnyOdometryAreDroppedThenTheDriveLocalizes) {
  for (std::size_t i = 0; i < 10; ++i) {
    EXPECT_FALSE(sendFrameOnly(frames_[i], std::chrono::milliseconds(300))) << "frame " << i;
  }
  // The odometry from the start of the drive, then the drive.
  EXPECT_GE(sendGoodRange(10, 70), 58U) << service_->log();
  const auto d = waitForDiagnostics(
      domain_, [](const auto& m) { return counter(m, "frames_processed") >= 58; }, std::chrono::seconds(10));
  EXPECT_EQ(counter(d, "dropped_no_odometry"), 10U);
  EXPECT_EQ(stateOf(*link_, cli::stampKey(frames_[69].stamp)), kTracking);
}

TEST_F(TimingFaults, LateAndOutOfOrderOdometryStillGivesEveryFrameItsPose) {
  EXPECT_EQ(sendGoodRange(0, 30), 30U) << service_->log();
  // Late: the frame first, its odometry 30 ms later (within odometry.wait_ms, 100 ms).
  std::size_t late_ok = 0;
  for (std::size_t i = 30; i < 60; ++i) {
    const std::size_t before = link_->poses().size();
    link_->publishFrame(frames_[i]);
    ++frames_sent_;
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    while (next_odo_ < odometry_.size() && odometry_[next_odo_].stamp <= frames_[i].stamp + 0.05) {
      link_->publishOdometry(odometry_[next_odo_++]);
    }
    late_ok += link_->poses().waitForCount(before + 1, scaledGuard(std::chrono::seconds(3))) ? 1 : 0;
  }
  EXPECT_EQ(late_ok, 30U);
  // Out of order: each pair of odometry samples sent newer first; the older one of each
  // pair is rejected, and the frames interpolate across the 0.2 s that remain.
  std::size_t swapped = 0;
  for (std::size_t i = 60; i < 100; i += 2) {
    if (next_odo_ + 1 >= odometry_.size()) break;
    link_->publishOdometry(odometry_[next_odo_ + 1]);
    link_->publishOdometry(odometry_[next_odo_]);
    next_odo_ += 2;
    ++swapped;
    EXPECT_TRUE(sendFrameOnly(frames_[i], scaledGuard(std::chrono::seconds(3)))) << "frame " << i;
    EXPECT_TRUE(sendGood(frames_[i + 1])) << "frame " << i + 1;
  }
  const auto d = waitForDiagnostics(
      domain_, [](const auto& m) { return counter(m, "frames_processed") >= 100; }, std::chrono::seconds(10));
  EXPECT_EQ(counter(d, "frames_processed"), 100U);
  EXPECT_EQ(counter(d, "odometry_rejected_out_of_order"), swapped);
  EXPECT_EQ(stateOf(*link_, cli::stampKey(frames_[99].stamp)), kTracking);
}

TEST_F(TimingFaults, ABurstOf1000StaleFramesGivesNoPoseAndTheDriveGoesOn) {
  EXPECT_EQ(sendGoodRange(0, 40), 40U) << service_->log();
  const std::size_t poses_before = link_->poses().size();
  for (int i = 0; i < 1000; ++i) {
    link_->publishFrame(frames_[static_cast<std::size_t>(i) % 40]);  // stamps already processed
    ++frames_sent_;
  }
  EXPECT_GE(sendGoodRange(40, 80), 38U) << "good frames after the burst";
  // Every pose after the burst is of a new frame: none of the stale stamps got a second.
  std::map<std::int64_t, int> per_stamp;
  for (const auto& e : link_->poses().entries(poses_before)) per_stamp[e.stamp_key]++;
  for (std::size_t i = 0; i < 40; ++i) EXPECT_EQ(per_stamp.count(cli::stampKey(frames_[i].stamp)), 0U);
  const auto d = waitForDiagnostics(
      domain_, [](const auto& m) { return counter(m, "frames_processed") >= 78; }, std::chrono::seconds(20));
  EXPECT_LE(counter(d, "frames_processed"), 80U);
  EXPECT_EQ(counter(d, "frames_processed") + counter(d, "frames_dropped"), counter(d, "frames_received"));
  EXPECT_GE(counter(d, "dropped_out_of_order") + counter(d, "dropped_queue_overflow"), 1U);
  EXPECT_EQ(stateOf(*link_, cli::stampKey(frames_[79].stamp)), kTracking);
  EXPECT_TRUE(service_->process().running());
}

TEST_F(TimingFaults, ClockJumpsOfAnHourForwardAndBackTrackAgainWithin5s) {
  const auto truth = io::readTum(tmp_ / "ds/groundtruth.tum");
  EXPECT_EQ(sendGoodRange(0, 60), 60U) << service_->log();
  // Sends frames [from, to) and their odometry with every stamp moved by `offset`; the
  // index of the first frame from `from` on that got a pose and a status saying TRACKING
  // (a dropped frame's status repeats the last state) (to: none).
  auto shifted = [&](std::size_t from, std::size_t to, double offset) {
    std::size_t tracking_at = to;
    for (std::size_t i = from; i < to; ++i) {
      while (next_odo_ < odometry_.size() && odometry_[next_odo_].stamp <= frames_[i].stamp + 0.05) {
        core::StampedPose o = odometry_[next_odo_++];
        o.stamp += offset;
        link_->publishOdometry(o);
      }
      io::DetectionFrame f = frames_[i];
      f.stamp += offset;
      const bool pose = sendFrameOnly(f, std::chrono::seconds(2));
      link_->status().waitForCount(link_->status().size() + 1, std::chrono::milliseconds(50));
      if (tracking_at == to && pose && stateOf(*link_, cli::stampKey(f.stamp)) == kTracking) tracking_at = i;
    }
    return tracking_at;
  };
  const std::size_t forward = shifted(60, 160, 3600.0);  // +1 h
  const std::size_t back = shifted(160, 260, 0.0);       // -1 h: the stamps as recorded
  const double error_forward = poseError(*link_, truth, frames_[110], 3600.0);
  const double error_back = poseError(*link_, truth, frames_[210], 0.0);
  std::cout << "clock +1 h: TRACKING at frame " << forward << " (jump at 60), error 5 s later " << error_forward
            << " m; -1 h: TRACKING at frame " << back << " (jump at 160), error 5 s later " << error_back << " m\n";
  // Tracking within 5 s of drive (50 frames at 10 Hz) after each jump.
  EXPECT_LT(forward, 60U + 50U);
  EXPECT_LT(back, 160U + 50U);
  // And on the road: 5 s after each jump the pose is where the ground truth is.
  EXPECT_LT(error_forward, 0.3);
  EXPECT_LT(error_back, 0.3);
  const auto d = waitForDiagnostics(
      domain_, [](const auto& m) { return counter(m, "odometry_clock_jumps") >= 1; }, std::chrono::seconds(10));
  EXPECT_EQ(counter(d, "odometry_clock_jumps"), 1U) << "the forward jump is no jump back";
  EXPECT_TRUE(service_->process().running());
}

TEST_F(TimingFaults, KilledAndRestartedMidDriveTracksAgainWithin5sOfDrive) {
  // The drive at real time (10 Hz), the way a vehicle keeps publishing: kill -9 after frame
  // 80, a new service started at once (its start-up on a thread of its own), frames sent on.
  const auto start = std::chrono::steady_clock::now();
  auto sendAtItsTime = [&](std::size_t i) {
    std::this_thread::sleep_until(start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                              std::chrono::duration<double>(frames_[i].stamp - frames_[0].stamp)));
    while (next_odo_ < odometry_.size() && odometry_[next_odo_].stamp <= frames_[i].stamp + 0.05) {
      link_->publishOdometry(odometry_[next_odo_++]);
    }
    link_->publishFrame(frames_[i]);
  };
  for (std::size_t i = 0; i <= 80; ++i) sendAtItsTime(i);
  ASSERT_TRUE(link_->poses().waitForCount(75, std::chrono::seconds(5))) << service_->log();
  ASSERT_EQ(::kill(service_->process().pid(), SIGKILL), 0);
  service_->process().wait(std::chrono::seconds(5));
  std::unique_ptr<ServiceUnderTest> restarted;
  std::thread starter([&] { restarted = std::make_unique<ServiceUnderTest>(tmp_ / "lanegeo.yaml", tmp_.path(), domain_); });
  for (std::size_t i = 81; i < 200; ++i) sendAtItsTime(i);
  starter.join();
  ASSERT_TRUE(restarted->started()) << restarted->log();
  service_ = std::move(restarted);
  link_->poses().waitForCount(link_->poses().size() + 1, std::chrono::seconds(1));
  // The first frame after the kill with a pose and a TRACKING status.
  std::size_t tracking_at = 200;
  for (std::size_t i = 81; i < 200 && tracking_at == 200; ++i) {
    const std::int64_t key = cli::stampKey(frames_[i].stamp);
    bool pose = false;
    for (const auto& e : link_->poses().entries()) pose = pose || e.stamp_key == key;
    if (pose && stateOf(*link_, key) == kTracking) tracking_at = i;
  }
  const double after_s = frames_[tracking_at < 200 ? tracking_at : 199].stamp - frames_[80].stamp;
  std::cout << "kill -9 after frame 80: TRACKING again at frame " << tracking_at << ", " << after_s
            << " s of drive after the kill\n";
  EXPECT_LT(tracking_at, 200U);
  EXPECT_LE(after_s, 5.0) << service_->log();
}

}  // namespace
}  // namespace lanegeo::test
