// The per-frame facade of the method. One Localizer per vehicle; not thread-safe itself,
// but many Localizers may share one std::shared_ptr<const LaneMap>.
//
// Per frame (process), each step a function of its own:
//   1 validate (stamp order, prior), predict x̄_i = x_{i-1} ⊕ (x̂_{i-1}⁻¹ x̂_i)
//   2 clean detections, DA-LMR (Eq. 6), pseudo-entropy S_i (Eq. 7)
//   3 re-acquire (reacquisition.hpp) while the track is in doubt (INITIALIZING, DEGRADED,
//     LOST): an exhaustive, ambiguity-tested search over the multi-frame submap
//     (detection_history.hpp), growing with the time in doubt; an accepted answer moves
//     x̄, the window and the history, and the state becomes TRACKING
//   4 search area Φ_i = Φ · min(1, S_i / S_min) (Eq. 8) or static Φ (baselines), widened
//     by the state machine; local map around x̄_i, DC-SAC / NN -> ΔT*, associations. A
//     sparse frame (< history.sparse_below_points) runs DC-SAC over the stacked submap
//     (multi-frame association); its own points are associated under that ΔT*
//   5 landmarks: Σ_i = Ψ(ΔT_{i-W..i}) (Eq. 9), Σ_ik = R(θ̄) J Σ_i Jᵀ R(θ̄)ᵀ (Eqs. 11-12) or
//     a fixed σ; residuals (window_graph.hpp): point-to-line for every associated
//     detection point (subsampled), point-to-point for matched marking ends
//     (marking_ends.hpp); relocalisation if ΔT* is a confident jump
//   6 add the frame to the window, solve; an unusable solve is reported (SolveFailed) and
//     its pose is not valid
//   7 report: frame quality -> TrackingStateMachine (tracking_state.hpp), Estimate
//
// A scene is "informative" when its self-tuning factor min(1, S_i / S_min) is at least
// relocalization.min_search_fraction (always, for the static baselines).
// Frame quality: Good when it associated enough (enoughAssociations: an absolute minimum,
// or a share of the frame's points for sparse frames), solved, and (informative scenes
// only) ΔT* did not hit the Φ_i bound (the true correction may lie outside the area; on a
// straight road a small Φ_i is hit all the time without meaning anything); Bad when it
// had detections but was not good; Neutral without detections.
// Search area per state: INITIALIZING and DEGRADED Φ (the full area), LOST
// Φ · lost_search_scale, TRACKING self-tuned (Eq. 8); after a warm start, the first
// state.warm_start_frames re-acquire over Φ · state.warm_start_search_scale (with
// re-acquisition off: search at least that box).
// Relocalisation: in an informative scene (never because of a widened search: a full-area
// search on a straight road aliases along the road),
// ΔT* exceeds jump_translation_m or jump_yaw_rad, and inliers ≥ min_inlier_ratio of the
// detection points, the whole window is moved by that correction and the stale
// associations of the older frames are dropped (they were made at the wrong poses).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "lanegeo/core/covariance.hpp"
#include "lanegeo/core/dc_sac.hpp"
#include "lanegeo/core/detection_history.hpp"
#include "lanegeo/core/distance_field.hpp"
#include "lanegeo/core/estimate.hpp"
#include "lanegeo/core/frame_detail.hpp"
#include "lanegeo/core/initial_pose.hpp"
#include "lanegeo/core/lane_map.hpp"
#include "lanegeo/core/local_map.hpp"
#include "lanegeo/core/localizer_config.hpp"
#include "lanegeo/core/marking.hpp"
#include "lanegeo/core/marking_ends.hpp"
#include "lanegeo/core/pseudo_entropy.hpp"
#include "lanegeo/core/random.hpp"
#include "lanegeo/core/track_snapshot.hpp"
#include "lanegeo/core/tracking_state.hpp"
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
  /// The window's inlier selector, required by graph.robust_loss = convex_relaxation
  /// (lib/relax; the offline tools set it). Kept across reset().
  void setInlierSelector(std::shared_ptr<WindowInlierSelector> selector) {
    graph_.setInlierSelector(std::move(selector));
  }
  /// Never throws; every problem is reported in the Estimate.
  Estimate process(const Frame& frame) noexcept;
  /// The same into `out`, whose strings' capacity is reused: with one Estimate kept by the
  /// caller, a frame in steady state allocates nothing (process(frame) returns a new one).
  void process(const Frame& frame, Estimate& out) noexcept;
  /// Forgets the track (window, Ψ window, history, state) and re-seeds the random engine.
  void reset();
  /// The track as another Localizer can continue it (warmStart); `valid` once a frame was
  /// used. Defined in localizer_warm_start.cpp.
  TrackSnapshot snapshot() const;
  /// Resets, then continues the track of `snapshot` (another Localizer's, same map and
  /// config): the next frame is predicted from its pose by the odometry since its stamp; a
  /// TRACKING track resumes DEGRADED (full search area until it is confirmed), other
  /// states as they were. Returns false (the Localizer stays reset) when the snapshot is
  /// not usable (trackSnapshotProblem).
  bool warmStart(const TrackSnapshot& snapshot);
  /// Resets, then starts the track around a given pose (ROS 2 `initialpose`): the next
  /// frame is predicted at initial.pose moved by the odometry since initial.odometry, the
  /// window's gauge prior is that pose with its covariance, and while the state is
  /// INITIALIZING (as after any reset) DC-SAC and re-acquisition search the area of the
  /// covariance (initialPoseSearchArea) instead of the full Φ; then the normal rules. The
  /// first frame's Estimate has `reinitialised` set. Returns false (nothing changes) when
  /// the pose is unusable (initialPoseProblem). Defined in localizer_warm_start.cpp.
  bool reinitialise(const InitialPose& initial, const InitialPoseSearch& search = {});

  const LocalizerConfig& config() const { return config_; }
  TrackingState state() const { return machine_.state(); }
  /// Whether the next frames record their FrameDetail (x̄, Φ_i, associations) for
  /// frameDetail(). Off by default; while off nothing is recorded or copied.
  void recordFrameDetail(bool on) { record_detail_ = on; }
  /// The detail of the last frame processed while recording was on (`recorded` false when
  /// that frame was skipped or not recorded).
  const FrameDetail& frameDetail() const { return detail_; }

 private:
  struct Detections {
    std::vector<DalmrPoint> points;  // vehicle frame
    std::vector<Polyline2> clean_polylines;
    std::vector<MarkingType> types;  // of clean_polylines (Unknown unless input.use_marking_type)
    double max_range_m = 0.0;
  };
  struct Step {  // the frame in flight
    double stamp = 0.0;    // s
    Pose2 predicted;       // x̄ (moved by an accepted re-acquisition)
    Detections det;
    bool informative = false;
    bool at_bound = false;
    bool solve_failed = false;
    Pose2 initial;         // x̄ ⊕ ΔT*: the new pose's initial estimate
    std::vector<GraphLandmark> landmarks;
  };
  // The buffers of a frame in flight, kept between frames so that a frame in steady state
  // allocates nothing: the Step itself (its vectors cleared, not freed), the clean
  // polylines' buffers not in use, and the scratch of the steps.
  struct Scratch {
    Step step;
    std::vector<Polyline2> polyline_pool;
    Polyline2 in_range;
    DalmrScratch dalmr;
    PseudoEntropyScratch entropy;
    EndScratch ends;
    std::vector<MarkingEnd> detected_ends;
    std::vector<EndMatch> end_matches;
    std::vector<DalmrPoint> submap;
    DcSacResult dcsac;
    std::vector<DalmrPoint> jump_check;
    std::vector<Association> jump_associations;
  };
  Step& beginStep();
  void processFrame(const Frame& frame, Estimate& e);
  bool validate(const Frame& frame, Estimate& e) const;
  /// How far the frame's prior is from the last frame used's (m).
  double priorStepM(const Frame& frame) const {
    return (frame.prior.translation() - last_prior_.translation()).norm();
  }
  /// After validate() refused `frame` for a prior jump: whether the jump has now stayed for
  /// input.prior_jump_restart_frames frames (then the caller restarts the track).
  bool priorJumpStayed(const Frame& frame);
  void prepareDetections(const Frame& frame, Estimate& e, Detections& d);
  void reacquireIfDue(const Frame& frame, Step& s, Estimate& e);
  SearchArea searchArea(double s) const;
  void associate(Step& s, Estimate& e);
  void addLandmarks(const DcSacResult& r, Step& s, Estimate& e);
  void relocalizeIfConfident(const DcSacResult& r, Step& s, Estimate& e);
  /// Whether the recent frames' detections (the history, stacked at x̄) fit the map better
  /// under `jumped` than under x̄ (RelocalizationConfig::min_history_points).
  bool historyConfirms(const Pose2& jumped, const Step& s);
  /// The map offset σ of the frame's line landmarks on short markings (CovarianceConfig::map_line_sigma_m).
  void addLineMapError(Step& s);
  void moveTrack(const Pose2& world_correction);
  void solveWindow(const Frame& frame, Step& s, Estimate& e);
  void report(const Step& s, Estimate& e);

  LocalizerConfig config_;
  std::uint64_t seed_;
  Xoshiro256ss rng_;  // portable (random.hpp): same stream on every standard library
  std::shared_ptr<const LaneMap> map_;
  LocalMap local_map_;
  DcSacWorkspace dcsac_workspace_;
  DistanceField field_;
  CorrectionWindow corrections_;
  WindowGraph graph_;
  DetectionHistory history_;
  TrackingStateMachine machine_;
  bool has_last_ = false;
  double last_stamp_ = 0.0;
  Pose2 last_prior_;
  // Frames in a row whose prior jumped beyond input.max_prior_jump_m and stayed (the last
  // of them: jump_prior_); at input.prior_jump_restart_frames the track restarts.
  std::size_t jump_frames_ = 0;
  Pose2 jump_prior_;
  Pose2 last_estimate_;
  double doubt_since_stamp_ = 0.0;       // stamp at which the state left TRACKING
  std::size_t frames_since_attempt_;      // frames since the last re-acquisition attempt
  std::string reacquisition_note_;        // the last attempt's outcome, for the reason
  std::size_t warm_frames_left_ = 0;      // used frames that still search the warm-start area
  // A given start (reinitialise): its pose until the first frame used, its search area
  // while INITIALIZING.
  bool has_initial_ = false;
  bool initial_placed_ = false;  // the first frame after reinitialise was used
  bool record_detail_ = false;   // recordFrameDetail
  Scratch scratch_;
  FrameDetail detail_;
  InitialPose initial_;
  SearchArea initial_area_;
};

}  // namespace lanegeo::core
