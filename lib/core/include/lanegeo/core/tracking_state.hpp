// The tracking state machine of the Localizer, as its own unit.
//
// Each processed frame is judged by the Localizer (see localizer.hpp) as
//   Good    it had detections and yielded enough associations (enoughAssociations) with a
//           usable solve, and (informative scenes only) ΔT* did not hit the Φ_i bound;
//   Bad     it had detections but did not;
//   Neutral it had no detections (empty frames say nothing about the track).
// Transitions (counters: consecutive bad frames, consecutive good frames, good frames in all):
//   any            -> TRACKING     on an accepted re-acquisition (reacquisition.hpp): the
//                                  pose was verified over the wide area;
//   any            -> LOST         after lost_after_frames consecutive bad frames;
//   not LOST       -> DEGRADED     after degrade_after_frames consecutive bad frames;
//   DEGRADED/LOST  -> TRACKING     after recover_after_frames consecutive good frames;
//   INITIALIZING   -> TRACKING     after init_frames good frames when no re-acquisition is
//                                  to confirm the start (init_requires_reacquisition false),
//                                  else after init_fallback_frames good frames (a start
//                                  where the wide search stays ambiguous still ends).
// Rules are applied in this order; the first that fires wins.
#pragma once

#include <cstddef>
#include <string>

#include "lanegeo/core/estimate.hpp"

namespace lanegeo::core {

struct StateConfig {
  // A frame has enough associations when they reach min_inliers, or min_inlier_ratio of its
  // detection points and at least min_inliers_floor: a sparse frame (a slow drive over a
  // sparsely marked map gives 12-20 points) can never reach an absolute minimum, and all
  // of its points associated is as good as a frame gets. 0.4 (was 0.6): a sparse frame's
  // 12 right associations beside one false positive of 10 points (the envelope gives 0-2
  // per frame) were thrown away; held-out seeds 11-30 of the multi-seed regression: ATE
  // better by > 1 cm on 38 of 160 runs, worse on 10 (README.md).
  std::size_t min_inliers = 15;          // associations that always suffice
  double min_inlier_ratio = 0.4;         // share of the frame's detection points that suffices
  std::size_t min_inliers_floor = 6;     // never fewer associations than this
  std::size_t init_frames = 5;           // good frames before INITIALIZING -> TRACKING
  bool init_requires_reacquisition = true;  // the start is confirmed by a re-acquisition
  std::size_t init_fallback_frames = 50; // ... or after this many good frames (5 s at 10 Hz)
  std::size_t degrade_after_frames = 5;  // consecutive bad frames -> DEGRADED (full Φ)
  std::size_t lost_after_frames = 30;    // consecutive bad frames -> LOST (Φ widened)
  std::size_t recover_after_frames = 3;  // consecutive good frames -> TRACKING
  // Φ multiplier while LOST. 1: LOST's DC-SAC searches Φ as DEGRADED does; the wider
  // search is re-acquisition's, which accepts only an unambiguous answer (a DC-SAC over a
  // sparse frame in Φ · 2 locked 9 m off on the Karlsruhe drive, README.md).
  double lost_search_scale = 1.0;
  // After a warm start (a track handed over from another Localizer, blind for the
  // handover) the first this many used frames re-acquire over Φ · warm_start_search_scale
  // (the larger of x and y: the odometry's drift over the gap, not a dash period along the
  // road) until one is accepted; with re-acquisition off they search at least that box.
  std::size_t warm_start_frames = 3;
  double warm_start_search_scale = 0.4;  // of Φ, in (0, 1]
};

/// Throws std::invalid_argument naming the field ("state.min_inlier_ratio ...").
void validateStateConfig(const StateConfig& config);

/// min_inliers reached, or (ratio of points and floor) reached; see StateConfig.
bool enoughAssociations(std::size_t associations, std::size_t detection_points,
                        const StateConfig& config);

enum class FrameQuality { Neutral, Good, Bad };

class TrackingStateMachine {
 public:
  explicit TrackingStateMachine(const StateConfig& config = {}) : config_(config) {}

  /// Applies one frame; returns the new state. `reacquired`: a re-acquisition was accepted
  /// in this frame; `reacquisition_used`: re-acquisition runs at all (else the plain
  /// init_frames rule ends INITIALIZING).
  TrackingState update(FrameQuality quality, bool reacquired, bool reacquisition_used);
  void reset();

  TrackingState state() const { return state_; }
  std::size_t badRun() const { return bad_run_; }
  std::size_t goodRun() const { return good_run_; }
  std::size_t goodTotal() const { return good_total_; }
  /// Frames since the state last was TRACKING (0 while TRACKING): how long the track has
  /// been in doubt; the re-acquisition widens its search with it.
  std::size_t framesInDoubt() const { return frames_in_doubt_; }
  /// Why the state is what it is, for Estimate::reason ("" while TRACKING).
  std::string describe() const;

 private:
  StateConfig config_;
  TrackingState state_ = TrackingState::Initializing;
  std::size_t good_total_ = 0, bad_run_ = 0, good_run_ = 0, frames_in_doubt_ = 0;
};

}  // namespace lanegeo::core
