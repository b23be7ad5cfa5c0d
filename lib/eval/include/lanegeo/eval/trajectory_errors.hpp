// Trajectory errors against ground truth, as dataset-format.md defines them:
//  - frames are matched by timestamp: each estimated pose is paired with the ground-truth
//    pose of the nearest stamp if the two stamps differ by at most max_stamp_difference_s
//    (each ground-truth pose is used at most once);
//  - ATE: RMSE of the 2-D position error over matched frames, with NO alignment;
//  - RPE: over consecutive estimated frames (estimate indices e, e+1, both matched), the
//    relative-motion error E = (G_e⁻¹ G_e+1)⁻¹ (P_e⁻¹ P_e+1); mean ‖t(E)‖ (m) and mean
//    |yaw(E)| (deg);
//  - coverage: matched frames / ground-truth frames (reported next to every figure);
//  - lateral / longitudinal RMSE: the position error e = t_est − t_gt projected on the
//    ground truth's heading θ: longitudinal = e·(cos θ, sin θ) (along), lateral =
//    e·(−sin θ, cos θ) (across, left positive);
//  - longest lateral excursion: the longest stretch of consecutive matched frames with
//    |lateral| > lateral_excursion_threshold_m, in s, from its first frame's stamp to the
//    stamp of the next matched frame (back inside, or the last frame's own stamp when the
//    drive ends outside); one frame at 10 Hz counts 0.1 s;
//  - with the estimate's covariances (covariance_consistency.hpp): mean NEES of the 2-D
//    position, e^T P⁻¹ e with P the 2x2 position block (world frame), and the share of
//    frames with NEES <= 5.991 (inside the 95 % ellipse, chi-square with 2 dof).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <vector>

#include "lanegeo/core/se2.hpp"

namespace lanegeo::eval {

struct MatchConfig {
  // Half a frame at 10 Hz would be 0.05 s; estimates are stamped with the detection stamp,
  // which the simulator and the paper's data put on the ground-truth stamps, so anything
  // above clock rounding (µs in TUM files) is a different frame. 5 ms tolerates rounding
  // and small clock jitter without ever pairing neighbouring 10 Hz frames.
  double max_stamp_difference_s = 0.005;
  double lateral_excursion_threshold_m = 0.5;  // "wrong lane": |lateral error| above this
};

/// One matched frame.
struct FrameError {
  double stamp = 0.0;                  // s, the estimate's stamp
  std::size_t estimate_index = 0;      // index into the estimate
  std::size_t groundtruth_index = 0;   // index into the ground truth
  double position_error_m = 0.0;       // ‖t_est − t_gt‖
  double longitudinal_error_m = 0.0;   // along the ground truth's heading (signed)
  double lateral_error_m = 0.0;        // across it, left positive
  double nees = std::numeric_limits<double>::quiet_NaN();  // NaN: no covariance given
  double rpe_translation_m = std::numeric_limits<double>::quiet_NaN();  // NaN: no pair
  double rpe_rotation_deg = std::numeric_limits<double>::quiet_NaN();   //   ending here
};

struct TrajectoryErrors {
  double ate_rmse_m = std::numeric_limits<double>::quiet_NaN();  // NaN if nothing matched
  double ate_max_m = std::numeric_limits<double>::quiet_NaN();
  double rpe_translation_mean_m = std::numeric_limits<double>::quiet_NaN();  // NaN if
  double rpe_rotation_mean_deg = std::numeric_limits<double>::quiet_NaN();   // no pair
  double lateral_rmse_m = std::numeric_limits<double>::quiet_NaN();       // NaN if nothing
  double longitudinal_rmse_m = std::numeric_limits<double>::quiet_NaN();  //   matched
  double longest_lateral_excursion_s = 0.0;  // 0 when |lateral| never exceeds the threshold
  // Covariance consistency: NaN when no covariance was given. A covariance whose position
  // block is not positive definite (or not finite) counts as NEES +inf (outside).
  double nees_mean = std::numeric_limits<double>::quiet_NaN();
  double ellipse95_share = std::numeric_limits<double>::quiet_NaN();  // in [0, 1]
  std::size_t estimate_frames = 0;
  std::size_t groundtruth_frames = 0;
  std::size_t matched_frames = 0;
  std::size_t rpe_pairs = 0;
  double coverage = 0.0;  // matched_frames / groundtruth_frames, in [0, 1]
  std::vector<FrameError> frames;  // one per matched frame, in estimate order
};

/// Errors of `estimate` against `groundtruth`. Both must be sorted by stamp
/// (non-decreasing); throws std::invalid_argument naming the trajectory and index if not,
/// or if a pose is not finite.
TrajectoryErrors evaluateTrajectory(const std::vector<core::StampedPose>& estimate,
                                    const std::vector<core::StampedPose>& groundtruth,
                                    const MatchConfig& config = {});
/// The same with the covariance of every estimated pose over (x, y, yaw), world frame,
/// m² / rad² (`covariances[i]` belongs to `estimate[i]`), which adds NEES and the 95 %
/// ellipse share. Throws std::invalid_argument when the sizes differ.
TrajectoryErrors evaluateTrajectory(const std::vector<core::StampedPose>& estimate,
                                    const std::vector<Eigen::Matrix3d>& covariances,
                                    const std::vector<core::StampedPose>& groundtruth,
                                    const MatchConfig& config = {});

}  // namespace lanegeo::eval
