// The detections of the last few seconds, stacked into the current vehicle frame: the
// multi-frame submap that re-acquisition (reacquisition.hpp) and sparse-frame association
// search over. A single sparse frame (a dozen points of one line) is too little to decide
// where the vehicle is; the last seconds hold the curves, line ends and junctions.
//
// Each frame is kept with the pose the Localizer estimated for it. The stack puts frame k's
// points into the current frame with the estimated relative motion x_now⁻¹ ⊕ x_k, where
// x_now is the current prediction: the estimates are the window graph's, smoothed by the
// odometry and motion priors, so they carry the prior's relative motion without its
// frame-to-frame jitter. A jump of the prior (kidnap, GNSS glitch) breaks that relation:
// the history is cleared when consecutive priors move more than max_prior_step_m or
// max_prior_step_yaw_rad, and when the Localizer moves the whole track (relocalisation,
// re-acquisition), the stored estimates are moved with it (applyCorrection).
#pragma once

#include <cstddef>
#include <vector>

#include "lanegeo/core/da_lmr.hpp"
#include "lanegeo/core/se2.hpp"
#include "lanegeo/core/slot_ring.hpp"

namespace lanegeo::core {

struct DetectionHistoryConfig {
  double window_s = 3.0;             // frames older than this are dropped (s)
  double max_travel_m = 60.0;        // ... and frames farther back along the track (m)
  std::size_t max_frames = 40;       // frames kept at most
  std::size_t points_per_frame = 24; // DA-LMR points kept per frame (uniform stride)
  double max_prior_step_m = 8.0;     // a larger prior step between frames clears it (m)
  double max_prior_step_yaw_rad = 0.15;  // ... likewise in yaw (rad)
  // Multi-frame association while tracking: a frame with fewer DA-LMR points than this is
  // associated (DC-SAC) over the stacked submap; its own points then become the landmarks.
  bool multi_frame_association = true;
  std::size_t sparse_below_points = 30;
  std::size_t max_submap_points = 200;  // stacked points DC-SAC sees, at most
};

void validateDetectionHistoryConfig(const DetectionHistoryConfig& config);

class DetectionHistory {
 public:
  explicit DetectionHistory(const DetectionHistoryConfig& config = {}) : config_(config) {}

  /// Adds a frame: its prior, the pose estimated for it, its DA-LMR points (vehicle frame).
  /// Frames without points are kept too (they carry the motion). Clears first on a prior
  /// jump (see the header).
  void push(double stamp, const Pose2& prior, const Pose2& estimate,
            const std::vector<DalmrPoint>& points);
  /// All kept points in the frame of `current` (world pose), newest frame first, at most
  /// max_points (older frames are cut first).
  std::vector<DalmrPoint> stacked(const Pose2& current, std::size_t max_points) const;
  /// stacked() appended to `out` (at most max_points of them): no allocation once `out`
  /// has the capacity.
  void appendStacked(const Pose2& current, std::size_t max_points, std::vector<DalmrPoint>& out) const;
  /// Moves every stored estimate by the world transform `correction` (left composition).
  void applyCorrection(const Pose2& correction);
  /// The prior of the newest frame would be `prior`: is that a jump (see push)?
  bool isPriorJump(const Pose2& prior) const;
  void clear() { frames_.clear(); }

  std::size_t frames() const { return frames_.size(); }
  std::size_t points() const;
  /// Length of the track the kept frames span (m, from the estimates).
  double travelM() const;

 private:
  struct Entry {
    double stamp = 0.0;
    Pose2 prior;
    Pose2 estimate;
    std::vector<DalmrPoint> points;
  };
  DetectionHistoryConfig config_;
  SlotRing<Entry> frames_;  // oldest first; slots reused
};

}  // namespace lanegeo::core
