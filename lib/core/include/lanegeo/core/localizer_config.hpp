// Every parameter of the Localizer, grouped per component, defaults and units in the
// fields. config/lanegeo.yaml mirrors this structure key by key (section = member name).
#pragma once

#include <string>
#include <vector>

#include "lanegeo/core/covariance.hpp"
#include "lanegeo/core/dc_sac.hpp"
#include "lanegeo/core/detection_history.hpp"
#include "lanegeo/core/lane_map.hpp"
#include "lanegeo/core/marking_ends.hpp"
#include "lanegeo/core/pseudo_entropy.hpp"
#include "lanegeo/core/reacquisition.hpp"
#include "lanegeo/core/tracking_state.hpp"
#include "lanegeo/core/window_graph.hpp"

namespace lanegeo::core {

struct SelfTuningConfig {
  bool enabled = true;  // false: Φ_i = Φ every frame (static DC-SAC / NN baselines)
  // S_min of Eq. 8 (1/m, < 0; S normalised as in pseudo_entropy.hpp). -0.3 /m ≈ two
  // rounded intersection corners in view; a straight road (S ≈ -0.04 /m from detector
  // noise) then gets ≈ 13 % of Φ, i.e. ±0.65 m / ±0.026 rad: enough to follow the slow
  // odometry drift, far too little to alias onto a neighbouring lane (≥ 3 m away).
  double s_min_per_m = -0.3;
  PseudoEntropyConfig entropy;
};

/// Relocalisation: when DC-SAC confidently moves the pose by a lot, the window follows.
struct RelocalizationConfig {
  bool enabled = true;
  double jump_translation_m = 0.5;  // |ΔT*| translation that counts as a jump (m)
  double jump_yaw_rad = 0.02;       // |ΔT*| yaw that counts as a jump (rad)
  double min_search_fraction = 0.5; // only when min(1, S_i/S_min) ≥ this (informative scene)
  double min_inlier_ratio = 0.5;    // inliers / detection points for a confident jump
  // A jump moves the whole window, so one frame's wrong association at an intersection
  // would carry every frame with it: the jump is made only when the recent frames'
  // detections (detection_history.hpp, stacked by the prior's motion, at most
  // history.max_submap_points) fit the map better after it than before (DC-SAC's truncated
  // score). With fewer stacked points than this there is nothing to test: made as before.
  // 0: no test.
  std::size_t min_history_points = 20;
};

/// Input validation and caps (item 8).
struct InputConfig {
  std::size_t max_points_per_polyline = 500;   // DA-LMR points kept per detection polyline
  std::size_t max_points_per_frame = 2000;     // DA-LMR points kept per frame
  std::size_t max_polylines_per_frame = 200;   // polylines beyond are ignored
  double max_detection_range_m = 80.0;         // detection points farther away are dropped
  double max_abs_coordinate_m = 1.0e7;         // |prior x|, |prior y| above: absurd (m)
  double max_prior_jump_m = 100.0;             // prior moved more since the last frame: skipped (m)
  // ... unless it stays there: this many frames in a row beyond max_prior_jump_m of the last
  // frame used, each within it of the one before (a GNSS re-fix, not a glitch), restart the
  // track from the new prior at the last of them.
  std::size_t prior_jump_restart_frames = 3;
  double min_segment_m = 0.01;                 // closer consecutive points are duplicates (m)
  double local_map_max_radius_m = 120.0;       // cap of the local-map query radius (m)
  bool use_marking_type = true;                // false: detection types are treated as Unknown
};

struct LocalizerConfig {
  std::string preset = "self_tuning_cov";  // name of the preset it was derived from
  LaneMapConfig map;  // used by whoever builds the LaneMap; the Localizer takes the
                      // DA-LMR parameters of the map it is given, so both always agree
  SelfTuningConfig self_tuning;
  DcSacConfig dcsac;
  CovarianceConfig covariance;
  WindowGraphConfig graph;
  MarkingEndConfig ends;  // marking ends as along-track landmarks (marking_ends.hpp)
  RelocalizationConfig relocalization;
  DetectionHistoryConfig history;      // the multi-frame submap (detection_history.hpp)
  ReacquisitionConfig reacquisition;   // wide search when in doubt (reacquisition.hpp)
  StateConfig state;                   // tracking_state.hpp
  InputConfig input;
};

/// The method presets: nn, dcsac, self_tuning, self_tuning_cov (default, the full
/// method), dcs, gnc. Throws std::invalid_argument naming the bad name and the valid ones.
LocalizerConfig presetConfig(const std::string& name);
std::vector<std::string> presetNames();

/// Checks ranges; throws std::invalid_argument naming the field ("dcsac.inlier_threshold_m").
void validateConfig(const LocalizerConfig& config);

}  // namespace lanegeo::core
