// Bad samples on lanegeo-service's input topics (NaN pose, empty polylines, a 100 000-point
// polyline, stamps going backwards, a 5 s odometry gap) never stop it: it keeps publishing
// poses for the good frames after them and counts the bad ones on /diagnostics.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <thread>
#include <vector>

#include "dds_service_link.hpp"
#include "lanegeo/io/dataset.hpp"
#include "lanegeo/io/tum.hpp"
#include "lanegeo_msgs/msg/LaneMarkingArrayPubSubTypes.h"
#include "nav_msgs/msg/OdometryPubSubTypes.h"
#include "raw_sample_writer.hpp"
#include "service_test_support.hpp"

namespace lanegeo::test {
namespace {

using cli::ServiceLink;

class BadSamples : public ::testing::Test {
 protected:
  void SetUp() override {
    simulateDataset("rural", 6, tmp_ / "ds");
    const io::Dataset ds = io::openDataset(tmp_ / "ds");
    odometry_ = io::readTum(ds.odometry_path);
    io::DetectionReader reader = io::openDetections(ds);
    io::DetectionFrame f;
    while (frames_.size() < 400 && reader.next(f)) frames_.push_back(f);
    ServiceConfigSpec spec;
    spec.startup_map = tmp_ / "ds/map.osm";
    spec.allowed_dirs = {tmp_.path()};
    writeServiceConfig(tmp_ / "lanegeo.yaml", spec);
    service_ = std::make_unique<ServiceUnderTest>(tmp_ / "lanegeo.yaml", tmp_.path(), domain_);
    ASSERT_TRUE(service_->started()) << service_->log();
    cli::DdsClientOptions o;
    o.domain_id = domain_;
    o.profile_file = loopbackProfile();
    link_ = std::make_unique<ServiceLink>(o, dds::Reliability::Reliable, "lanegeo_test_bad_samples");
    link_->waitForService(std::chrono::seconds(15));
  }
  void TearDown() override {
    link_.reset();
    if (service_) {
      EXPECT_EQ(service_->process().terminate(), std::optional<int>(0)) << service_->log();
    }
  }

  /// Odometry up to and just past the frame's stamp (from odometry index `next_odo_`),
  /// then the frame; true when its pose arrived within 3 s.
  bool sendGood(const io::DetectionFrame& frame) {
    while (next_odo_ < odometry_.size() && odometry_[next_odo_].stamp <= frame.stamp) {
      link_->publishOdometry(odometry_[next_odo_++]);
    }
    if (next_odo_ < odometry_.size()) link_->publishOdometry(odometry_[next_odo_++]);
    return sendFrameOnly(frame, std::chrono::milliseconds(3000));
  }
  /// true when a pose of the frame's stamp arrived after sending it (within `wait`).
  bool sendFrameOnly(const io::DetectionFrame& frame, std::chrono::milliseconds wait) {
    const std::size_t before = link_->poses().size();
    const std::int64_t key = cli::stampKey(frame.stamp);
    link_->publishFrame(frame);
    ++frames_sent_;
    const auto deadline = std::chrono::steady_clock::now() + wait;
    while (std::chrono::steady_clock::now() < deadline) {
      link_->poses().waitForCount(before + 1, std::chrono::milliseconds(20));
      for (const auto& e : link_->poses().entries(before)) {
        if (e.stamp_key == key) return true;
      }
    }
    return false;
  }
  /// Sends good frames [from, to); the number that got their pose.
  std::size_t sendGoodRange(std::size_t from, std::size_t to) {
    std::size_t ok = 0;
    for (std::size_t i = from; i < to; ++i) ok += sendGood(frames_[i]);
    return ok;
  }

  TempDir tmp_;
  std::uint32_t domain_ = serviceTestDomain();
  std::unique_ptr<ServiceUnderTest> service_;
  std::unique_ptr<ServiceLink> link_;
  std::vector<core::StampedPose> odometry_;
  std::vector<io::DetectionFrame> frames_;
  std::size_t next_odo_ = 0;
  std::size_t frames_sent_ = 0;
};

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
