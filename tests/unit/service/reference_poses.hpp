// What the service must publish for a drive: the Localizer run directly on its first
// frames, each prior interpolated from the odometry by core (as `lanegeo run` does).
#pragma once

#include <gtest/gtest.h>

#include <vector>

#include "lanegeo/core/localizer.hpp"
#include "lanegeo/core/prior_interpolation.hpp"
#include "lanegeo/service/service_config.hpp"
#include "lanegeo/sim/simulated_drive.hpp"

namespace lanegeo::test {

/// Frames first .. first + frames - 1 of the drive, from a fresh Localizer.
inline std::vector<core::StampedPose> referencePoses(const sim::SimulatedDrive& drive,
                                                     const service::ServiceConfig& config,
                                                     std::shared_ptr<const core::LaneMap> map,
                                                     std::size_t frames, std::size_t first = 0) {
  core::Localizer reference(config.localizer, config.seed);
  reference.setMap(std::move(map));
  std::vector<core::StampedPose> out;
  for (std::size_t i = first; i < first + frames && i < drive.detections.size(); ++i) {
    const auto& d = drive.detections[i];
    core::Frame f{d.stamp, core::interpolatePose(drive.odometry, d.stamp).pose, d.markings};
    const core::Estimate e = reference.process(f);
    if (e.pose_valid) out.push_back({e.stamp, e.pose});
  }
  return out;
}

/// Bit-identical poses (stamp, x, y, yaw).
inline void expectSamePoses(const std::vector<core::StampedPose>& got,
                            const std::vector<core::StampedPose>& expected) {
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(got[i].stamp, expected[i].stamp) << "pose " << i;
    EXPECT_EQ(got[i].pose.x, expected[i].pose.x) << "pose " << i;
    EXPECT_EQ(got[i].pose.y, expected[i].pose.y) << "pose " << i;
    EXPECT_EQ(got[i].pose.yaw, expected[i].pose.yaw) << "pose " << i;
  }
}

}  // namespace lanegeo::test
