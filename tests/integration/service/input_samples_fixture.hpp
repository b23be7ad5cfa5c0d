// The fixture of the tests that send chosen input samples to lanegeo-service one by one:
// a service on a simulated drive's map (rural, seed 6), a client link, the drive's odometry
// and first 400 frames, and senders that wait for each frame's pose.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <thread>
#include <vector>

#include "dds_service_link.hpp"
#include "lanegeo/io/dataset.hpp"
#include "lanegeo/io/tum.hpp"
#include "service_test_support.hpp"

namespace lanegeo::test {

class InputSamplesTest : public ::testing::Test {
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
    link_ = std::make_unique<cli::ServiceLink>(o, dds::Reliability::Reliable, "lanegeo_test_bad_samples");
    link_->waitForService(std::chrono::seconds(15));
  }
  void TearDown() override {
    link_.reset();
    if (service_) {
      EXPECT_EQ(service_->process().terminate(), std::optional<int>(0)) << service_->log();
    }
  }

  /// Odometry up to and just past the frame's stamp (from odometry index `next_odo_`),
  /// then the frame; true when its pose arrived (within 3 s, times the sanitizer builds'
  /// scale: what is asserted is that it arrives, not when).
  bool sendGood(const io::DetectionFrame& frame) {
    while (next_odo_ < odometry_.size() && odometry_[next_odo_].stamp <= frame.stamp) {
      link_->publishOdometry(odometry_[next_odo_++]);
    }
    if (next_odo_ < odometry_.size()) link_->publishOdometry(odometry_[next_odo_++]);
    return sendFrameOnly(frame, scaledGuard(std::chrono::milliseconds(3000)));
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
  std::unique_ptr<cli::ServiceLink> link_;
  std::vector<core::StampedPose> odometry_;
  std::vector<io::DetectionFrame> frames_;
  std::size_t next_odo_ = 0;
  std::size_t frames_sent_ = 0;
};

}  // namespace lanegeo::test
