// Bad samples on lanegeo-service's input topics (NaN pose, empty polylines, a 100 000-point
// polyline, stamps going backwards, a 5 s odometry gap) never stop it: it keeps publishing
// poses for the good frames after them and counts the bad ones on /diagnostics.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <thread>
#include <vector>

#include "input_samples_fixture.hpp"
#include "lanegeo/io/dataset.hpp"
#include "lanegeo/io/tum.hpp"
#include "lanegeo_msgs/msg/LaneMarkingArrayPubSubTypes.h"
#include "nav_msgs/msg/OdometryPubSubTypes.h"
#include "raw_sample_writer.hpp"
#include "service_test_support.hpp"

namespace lanegeo::test {
namespace {

using BadSamples = InputSamplesTest;

TEST_F(BadSamples, ServiceKeepsPublishingAndCountsThem) {
  ASSERT_GE(frames_.size(), 200U);
  EXPECT_EQ(sendGoodRange(0, 20), 20U) << service_->log();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::chrono::milliseconds short_wait(500);

  // NaN odometry pose (just after the newest good sample): rejected, counted.
  link_->publishOdometry({odometry_[next_odo_ - 1].stamp + 0.01, {nan, 1.0, 0.0}});
  // Odometry going backwards: rejected, counted.
  link_->publishOdometry(odometry_[next_odo_ - 3]);
  EXPECT_EQ(sendGoodRange(20, 25), 5U) << "good frames after bad odometry";

  // Empty polylines: a marking without points and one with a single point.
  io::DetectionFrame empty = frames_[25];
  empty.markings.assign(2, core::DetectedMarking{});
  empty.markings[1].points.emplace_back(5.0, 1.0);
  sendGood(empty);
  EXPECT_EQ(sendGoodRange(26, 31), 5U) << "good frames after empty polylines";

  // One polyline of 100 000 points (a 2.4 MB sample, fragmented on the wire).
  io::DetectionFrame huge = frames_[31];
  core::DetectedMarking line;
  for (int i = 0; i < 100000; ++i) line.points.emplace_back(3.0 + 1e-3 * i, 1.75);
  huge.markings = {line};
  sendGood(huge);
  EXPECT_EQ(sendGoodRange(32, 37), 5U) << "good frames after the 100 000-point polyline";

  // A detection stamp going backwards: dropped as out of order.
  EXPECT_FALSE(sendFrameOnly(frames_[30], short_wait));
  EXPECT_EQ(sendGoodRange(37, 42), 5U) << "good frames after a stamp going backwards";

  // Odometry gap of 5 s: no odometry between frame 41 and 5 s later; a frame inside the
  // gap has no prior (dropped, counted); the frames after the gap localize again.
  const double gap_end = frames_[41].stamp + 5.0;
  std::size_t after_gap = 42;
  while (after_gap < frames_.size() && frames_[after_gap].stamp < gap_end) ++after_gap;
  ASSERT_LT(after_gap + 20, frames_.size());
  while (next_odo_ < odometry_.size() && odometry_[next_odo_].stamp < gap_end) ++next_odo_;
  link_->publishOdometry(odometry_[next_odo_++]);  // the first sample after the gap
  EXPECT_FALSE(sendFrameOnly(frames_[(42 + after_gap) / 2], short_wait)) << "frame inside the gap";
  EXPECT_GE(sendGoodRange(after_gap, after_gap + 20), 18U) << "good frames after the gap";

  const std::size_t sent = frames_sent_;
  const auto d = waitForDiagnostics(
      domain_,
      [sent](const auto& m) {
        return counter(m, "frames_processed") + counter(m, "frames_dropped") + 1 >= sent;
      },
      std::chrono::seconds(10));
  // The service's lane_markings reader is best effort: the 2.4 MB sample (1700 UDP
  // fragments) may be lost on the way; every other frame arrives on loopback.
  EXPECT_GE(counter(d, "frames_received") + 1, sent);
  EXPECT_LE(counter(d, "frames_received"), sent);
  EXPECT_EQ(counter(d, "frames_processed") + counter(d, "frames_dropped"),
            counter(d, "frames_received"));
  EXPECT_GE(counter(d, "odometry_rejected_nonfinite"), 1U);
  EXPECT_GE(counter(d, "odometry_rejected_out_of_order"), 1U);
  EXPECT_GE(counter(d, "dropped_out_of_order"), 1U);
  EXPECT_GE(counter(d, "dropped_odometry_gap"), 1U);
  EXPECT_TRUE(service_->process().running());
}

// Malformed CDR payloads on both input topics (tests/fuzz findings): an unknown
// encapsulation made the generated deserialize throw through the reader's listener and
// ended the process (std::terminate); the guarded type support drops them.
TEST_F(BadSamples, MalformedCdrPayloadsAreDroppedAndTheServiceGoesOn) {
  ASSERT_GE(frames_.size(), 60U);
  EXPECT_EQ(sendGoodRange(0, 20), 20U) << service_->log();
  dds::ParticipantOptions o;
  o.domain_id = domain_;
  o.profile_file = loopbackProfile();
  o.name = "lanegeo_test_raw_samples";
  RawSampleWriter<nav_msgs::msg::OdometryPubSubType> odometry(o, dds::topicName("", dds::names::kOdometry));
  RawSampleWriter<lanegeo_msgs::msg::LaneMarkingArrayPubSubType> markings(
      o, dds::topicName("", dds::names::kLaneMarkings));
  const std::vector<std::vector<std::uint8_t>> bad = {
      {0xec, 0x00, 0x01, 0x00, 0x00, 0x00, 0xf1, 0x53},  // non-zero first byte (fuzz reproducer)
      {0x00, 0x04, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00},  // unknown CDR kind
      {0x00, 0x01, 0x00}};                               // truncated header
  ASSERT_TRUE(odometry.waitForMatch(std::chrono::seconds(10)));
  ASSERT_TRUE(markings.waitForMatch(std::chrono::seconds(10)));
  for (int round = 0; round < 3; ++round) {
    for (const auto& bytes : bad) {
      EXPECT_TRUE(odometry.write(bytes));
      EXPECT_TRUE(markings.write(bytes));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  EXPECT_TRUE(service_->process().running()) << service_->log();
  EXPECT_EQ(sendGoodRange(20, 40), 20U) << "good frames after the malformed samples\n" << service_->log();
  EXPECT_TRUE(service_->process().running());
}

}  // namespace
}  // namespace lanegeo::test
