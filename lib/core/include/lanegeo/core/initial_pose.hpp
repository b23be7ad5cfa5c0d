// A pose to (re)start a track from, given from outside (ROS 2 `initialpose`, RViz's
// "2D Pose Estimate"): Localizer::reinitialise. The given covariance becomes the search
// area of the INITIALIZING frames that follow, instead of the full Φ.
#pragma once

#include <Eigen/Core>
#include <string>

#include "lanegeo/core/search_area.hpp"
#include "lanegeo/core/se2.hpp"

namespace lanegeo::core {

struct InitialPose {
  Pose2 pose;      // where the vehicle is, world frame (m, rad)
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  // of pose (x, y, yaw), world, m² / rad²
  Pose2 odometry;  // the prior (odometry pose) at the same instant; the next frame is placed
                   // at pose ⊕ (odometry⁻¹ ⊕ its prior)
};

/// How the covariance becomes the search area (vehicle frame of the pose).
struct InitialPoseSearch {
  double sigmas = 3.0;             // half-width = this many σ per axis
  double min_translation_m = 0.5;  // bounds of the translation half-widths (m)
  double max_translation_m = 12.0; // (reacquisition.max_extent_m's default)
  double min_yaw_rad = 0.02;       // bounds of the yaw half-width (rad)
  double max_yaw_rad = 0.8;
};

/// "" when `initial` can start a track, else what is wrong ("pose is not finite").
std::string initialPoseProblem(const InitialPose& initial);
/// Throws std::invalid_argument naming the field of a bad search config.
void validateInitialPoseSearch(const InitialPoseSearch& search);

/// The search area of `initial`: the position covariance rotated into the pose's frame,
/// C_v = Rᵀ C_xy R, half-widths sigmas·√diag(C_v) and sigmas·σ_yaw, each clamped to its
/// bounds (a negative or NaN variance counts as 0).
SearchArea initialPoseSearchArea(const InitialPose& initial, const InitialPoseSearch& search);

}  // namespace lanegeo::core
