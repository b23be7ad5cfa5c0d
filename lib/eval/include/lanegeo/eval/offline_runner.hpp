// Runs a per-frame localisation step over a recorded or simulated drive, frame by frame:
// each detection frame gets the prior interpolated from the odometry at its stamp
// (dataset-format.md: "a detection frame's pose is the prior interpolated at this stamp"),
// is handed to the step, and the step's result is collected. The step is a function so
// this file needs no knowledge of the method's internals (localizer_step.hpp binds it to
// core::Localizer).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "lanegeo/core/marking.hpp"
#include "lanegeo/core/se2.hpp"
#include "lanegeo/eval/pose_interpolation.hpp"
#include "lanegeo/io/detection_frame.hpp"

namespace lanegeo::eval {

/// What one step reports about one frame (one line of frames.csv).
struct FrameRecord {
  double stamp = 0.0;                 // s
  bool has_pose = false;              // false: the method gave no estimate for this frame
  core::Pose2 pose;                   // estimate x_i, world frame
  // Covariance of (x, y, yaw) of the pose, world frame, m² / rad²: Estimate::covariance,
  // the matrix the service publishes. NaN when the step gives none.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Constant(std::numeric_limits<double>::quiet_NaN());
  double pseudo_entropy = std::numeric_limits<double>::quiet_NaN();  // S_i (Eq. 7)
  core::Pose2 search_area;            // Φ_i: x (m), y (m), yaw (rad) half-widths (Eq. 8)
  std::size_t detections = 0;         // detected polylines in the frame
  std::size_t detection_points = 0;   // DA-LMR points of the detections
  std::size_t associations = 0;       // |A_i|
  core::Pose2 correction;             // ΔT* of DC-SAC, relative to the prediction x̄_i
  std::string state;                  // the method's state name (e.g. "tracking")
  double processing_time_ms = 0.0;    // wall time of the step
};

using FrameSource = std::function<bool(io::DetectionFrame&)>;  // false at the end
using FrameStep = std::function<FrameRecord(const core::Frame&)>;
using ProgressCallback = std::function<void(std::size_t frames_done)>;

struct OfflineRunConfig {
  PoseInterpolationConfig prior_interpolation;  // how the prior is read off the odometry
  std::size_t max_warnings = 20;                // further warnings are only counted
  std::size_t max_frames = 10'000'000;          // bound on the frame loop (~11 days at 10 Hz)
};

struct OfflineRunResult {
  std::vector<core::StampedPose> estimate;  // frames with has_pose, in order
  std::vector<Eigen::Matrix3d> estimate_covariance;  // FrameRecord::covariance of each
  std::vector<FrameRecord> frames;          // every frame handed to the step
  std::size_t frames_read = 0;
  std::size_t frames_without_prior = 0;     // skipped: no odometry at their stamp
  std::vector<std::string> warnings;
  std::size_t warnings_suppressed = 0;
  double wall_time_s = 0.0;
};

/// The frame as the method sees it: detections plus the prior at their stamp.
/// Returns false (and leaves `frame` untouched) when the odometry has no pose there.
bool buildFrame(const io::DetectionFrame& detections,
                const std::vector<core::StampedPose>& odometry,
                const PoseInterpolationConfig& config, core::Frame& frame,
                InterpolationStatus* status = nullptr);

/// Runs `step` over every frame of `source`. `odometry` sorted by stamp. Exceptions of
/// `source` (e.g. a bad line in detections.jsonl) propagate unchanged.
OfflineRunResult runOffline(const std::vector<core::StampedPose>& odometry,
                            const FrameSource& source, const FrameStep& step,
                            const OfflineRunConfig& config = {},
                            const ProgressCallback& progress = {});

/// A FrameSource over frames held in memory (e.g. a simulated drive).
FrameSource frameSourceOf(const std::vector<io::DetectionFrame>& frames);

}  // namespace lanegeo::eval
