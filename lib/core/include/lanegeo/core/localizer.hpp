// The per-frame facade of the method. One Localizer per vehicle; not thread-safe itself,
// but many Localizers may share one std::shared_ptr<const LaneMap>.
//
// Per frame (process):
//   1 validate (stamp order, prior), predict x̄_i = x_{i-1} ⊕ (x̂_{i-1}⁻¹ x̂_i)
//   2 clean detections, DA-LMR (Eq. 6), pseudo-entropy S_i (Eq. 7)
//   3 search area Φ_i = Φ · min(1, S_i / S_min) (Eq. 8) or static Φ (baselines), widened
//     by the state machine
//   4 local map around x̄_i (k-d tree), DC-SAC / NN -> ΔT*, associations
//   5 Σ_i = Ψ(ΔT_{i-W..i}) (Eq. 9), Σ_ik = J Σ_i Jᵀ (Eqs. 11-12), or a fixed sigma
//   6 relocalisation if ΔT* is a confident jump, add the frame to the window, solve
//   7 state machine, Estimate
//
// A scene is "informative" when its self-tuning factor min(1, S_i / S_min) is at least
// relocalization.min_search_fraction (always, for the static baselines).
// State rule. A frame is "bad" when it had detections but yielded fewer than
// state.min_inliers associations, found no map nearby, or (informative scenes only) its ΔT*
// hit the Φ_i bound: the true correction may lie outside the area. On a straight road a
// small Φ_i is hit all the time without meaning anything (the graph still corrects the pose
// from the NN associations). Frames without detections are neutral.
//   INITIALIZING: Φ_i = Φ (the full area: the prior is metres off at the start, more than a
//          self-tuned area on a straight road could correct) -> TRACKING after init_frames
//          good frames;
//   any -> DEGRADED after degrade_after_frames consecutive bad frames: Φ_i = Φ (the full
//          area, self-tuning overridden) to re-acquire the map;
//   DEGRADED -> LOST after lost_after_frames consecutive bad frames: Φ_i = Φ · lost_search_scale;
//   DEGRADED / LOST -> TRACKING after recover_after_frames consecutive good frames.
// Relocalisation: in an informative scene (never because of a widened search: a full-area
// search on a straight road aliases along the road),
// ΔT* exceeds jump_translation_m or jump_yaw_rad, and inliers ≥ min_inlier_ratio of the
// detection points, the whole window is moved by that correction and the stale
// associations of the older frames are dropped (they were made at the wrong poses).
#pragma once

#include <cstdint>
#include <memory>

#include "lanegeo/core/covariance.hpp"
#include "lanegeo/core/estimate.hpp"
#include "lanegeo/core/lane_map.hpp"
#include "lanegeo/core/local_map.hpp"
#include "lanegeo/core/localizer_config.hpp"
#include "lanegeo/core/marking.hpp"
#include "lanegeo/core/random.hpp"
#include "lanegeo/core/window_graph.hpp"

namespace lanegeo::core {

class Localizer {
 public:
  /// Throws std::invalid_argument for an invalid config (validateConfig).
  explicit Localizer(LocalizerConfig config = presetConfig("self_tuning_cov"),
                     std::uint64_t seed = 1);

  /// Sets (or with nullptr clears) the map. The track continues: a new map only changes
  /// what the next frames are associated with.
  void setMap(std::shared_ptr<const LaneMap> map);
  /// Never throws; every problem is reported in the Estimate.
  Estimate process(const Frame& frame) noexcept;
  /// Forgets the track (window, Ψ window, state) and re-seeds the random engine.
  void reset();

  const LocalizerConfig& config() const { return config_; }
  TrackingState state() const { return state_; }

 private:
  struct Detections;
  void processFrame(const Frame& frame, Estimate& e);
  bool validate(const Frame& frame, Estimate& e) const;
  Detections prepareDetections(const Frame& frame, Estimate& e) const;
  SearchArea searchArea(double s) const;
  void updateState(Estimate& e, bool had_detections, bool good);

  LocalizerConfig config_;
  std::uint64_t seed_;
  Xoshiro256ss rng_;  // portable (random.hpp): same stream on every standard library
  std::shared_ptr<const LaneMap> map_;
  LocalMap local_map_;
  CorrectionWindow corrections_;
  WindowGraph graph_;
  bool has_last_ = false;
  double last_stamp_ = 0.0;
  Pose2 last_prior_;
  Pose2 last_estimate_;
  TrackingState state_ = TrackingState::Initializing;
  std::size_t good_total_ = 0, bad_run_ = 0, good_run_ = 0;
};

}  // namespace lanegeo::core
