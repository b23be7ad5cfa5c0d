// Trajectory errors against ground truth, as dataset-format.md defines them:
//  - frames are matched by timestamp: each estimated pose is paired with the ground-truth
//    pose of the nearest stamp if the two stamps differ by at most max_stamp_difference_s
//    (each ground-truth pose is used at most once);
//  - ATE: RMSE of the 2-D position error over matched frames, with NO alignment;
//  - RPE: over consecutive estimated frames (estimate indices e, e+1, both matched), the
//    relative-motion error E = (G_e⁻¹ G_e+1)⁻¹ (P_e⁻¹ P_e+1); mean ‖t(E)‖ (m) and mean
//    |yaw(E)| (deg);
//  - coverage: matched frames / ground-truth frames (reported next to every figure).
#pragma once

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
};

/// One matched frame.
struct FrameError {
  double stamp = 0.0;                  // s, the estimate's stamp
  std::size_t estimate_index = 0;      // index into the estimate
  std::size_t groundtruth_index = 0;   // index into the ground truth
  double position_error_m = 0.0;       // ‖t_est − t_gt‖
  double rpe_translation_m = std::numeric_limits<double>::quiet_NaN();  // NaN: no pair
  double rpe_rotation_deg = std::numeric_limits<double>::quiet_NaN();   //   ending here
};

struct TrajectoryErrors {
  double ate_rmse_m = std::numeric_limits<double>::quiet_NaN();  // NaN if nothing matched
  double ate_max_m = std::numeric_limits<double>::quiet_NaN();
  double rpe_translation_mean_m = std::numeric_limits<double>::quiet_NaN();  // NaN if
  double rpe_rotation_mean_deg = std::numeric_limits<double>::quiet_NaN();   // no pair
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

}  // namespace lanegeo::eval
