// What a Localizer's track needs to go on in another Localizer: the fleet's warm start
// after a handover between shards (Localizer::snapshot / Localizer::warmStart). Bounded:
// three poses' worth of numbers, a 3x3 covariance and at most covariance.window_frames
// corrections of the Ψ window (Eq. 9).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "lanegeo/core/estimate.hpp"
#include "lanegeo/core/se2.hpp"

namespace lanegeo::core {

struct TrackSnapshot {
  bool valid = false;   // the Localizer had used a frame (since its start or last reset)
  double stamp = 0.0;   // of the last frame used (s)
  Pose2 pose;           // its estimate, world frame (m, rad)
  Pose2 odometry;       // its prior: the odometry pose at `stamp` (the odometry's frame)
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  // of pose (x, y, yaw), m² / rad²
  TrackingState state = TrackingState::Initializing;
  std::vector<Pose2> corrections;  // the Ψ window's ΔT, oldest first (sensor frame)
};

/// "" when `snapshot` can seed a track, else what is wrong with it ("pose is not finite").
std::string trackSnapshotProblem(const TrackSnapshot& snapshot);

}  // namespace lanegeo::core
