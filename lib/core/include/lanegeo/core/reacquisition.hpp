// Re-acquisition (ours, not in the paper): where is the vehicle when the track is in doubt
// (INITIALIZING, DEGRADED, LOST)? DC-SAC over one frame with Φ of 5 m cannot answer when
// the prior is further off than Φ (a GNSS bias of σ 2.5 m is 6 m off one time in 25), nor
// when the frame is sparse. This searches the multi-frame submap (detection_history.hpp)
// exhaustively over a square of half-width E (growing with the time in doubt, up to the
// prior's uncertainty) and yaw ±yaw_extent_rad, and accepts only an unambiguous answer.
//
// Scan: corrections ΔT = (θ, t) on a lattice (coarse_step_m; yaw step so that the
// farthest stacked point moves at most coarse_step_m, capped at max_yaw_step_rad; rotation
// about the points' centroid, so a yaw step moves no point more than that) are scored like
// DC-SAC scores, s(ΔT) = Σ_k min(d_k², τ²) / (n τ²) ∈ [0, 1], with d_k the distance of
// point k under x̄ ⊕ ΔT to the nearest compatible marking (distance_field.hpp). Scoring
// stops early once the partial sum exceeds best + margin (exact for what is kept below).
// A two-level pyramid keeps it cheap: level 1 scores every other lattice cell per axis
// with τ tripled and the margin doubled; the lattice cells around its best max_seeds are
// scored.
// Decision over the near-best set N = {ΔT : s(ΔT) ≤ s* + ambiguity_margin}:
//   - the best must match: 1 - s* ≥ min_matched_fraction;
//   - N within distinct_m of the best: unambiguous, accept the best;
//   - N spread along one line (a ridge: every member within distinct_m of the line through
//     the best along N's principal direction u): the position across u is determined, along
//     u it is not (a straight road drawn as one polyline, or dashes that alias every
//     period). Accept the member of N closest to no correction along u: the lateral offset
//     and yaw are corrected, the along-track position stays with the prediction;
//     The line must run along the road (within ridge_max_angle_rad of the heading): a row
//     across it is lanes alike;
//   - otherwise (two lanes, two roads that fit about as well): ambiguous, rejected. A lock
//     two lanes off never happens here: it would need the wrong lane to fit as well as the
//     right one, and then nothing is accepted.
// The accepted coarse answer is refined by a fine scan (fine_step_m, τ = fine_inlier_m)
// within one coarse step of it.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "lanegeo/core/da_lmr.hpp"
#include "lanegeo/core/distance_field.hpp"
#include "lanegeo/core/lane_map.hpp"
#include "lanegeo/core/se2.hpp"

namespace lanegeo::core {

struct ReacquisitionConfig {
  bool enabled = true;
  // One attempt per this many frames in doubt, at most. 2 (was 5): the doubt ends sooner;
  // held-out seeds 11-30 of the multi-seed regression: ATE better by > 1 cm on 10 of 160
  // runs, worse on 1 (+0.010 m); frames in doubt took 0.86 ms (median) on the Karlsruhe
  // aerial drive, seed 5, against 0.10 ms tracking (README.md).
  std::size_t period_frames = 2;
  std::size_t min_frames = 1;          // frames (this one included) needed before an attempt
  std::size_t min_points = 40;         // stacked points needed
  std::size_t max_points = 120;        // stacked points scored (newest first)
  double initial_extent_m = 6.0;       // E when the doubt starts (m)
  double growth_m_per_s = 3.0;         // E grows with the time in doubt (m/s) ...
  double max_extent_m = 12.0;          // ... up to this: ~5σ of a 2.5 m GNSS bias (m)
  double yaw_extent_rad = 0.25;        // yaw searched, ± (rad)
  double coarse_step_m = 0.5;          // translation grid of the scan (m)
  double max_yaw_step_rad = 0.02;      // yaw grid, at most (rad)
  std::size_t max_hypotheses = 80000;  // the lattice is coarsened to stay below (bound)
  std::size_t max_seeds = 600;         // level-1 hypotheses refined on the lattice (bound)
  double inlier_radius_m = 0.5;        // τ of the coarse score (m)
  double fine_step_m = 0.1;            // translation grid of the refinement (m)
  double fine_inlier_m = 0.3;          // τ of the refinement score (m)
  double field_cell_m = 0.2;           // distance-field cell (m)
  double min_matched_fraction = 0.4;   // 1 - s* at least
  double ambiguity_margin = 0.08;      // N: score within this of the best
  double distinct_m = 1.5;             // hypotheses this far apart are distinct (m)
  // A ridge must run along the road: its direction at most this far from the heading of
  // x̄. Hypotheses in a row across the road are lanes (or rows of dashes) alike, not an
  // unobserved along-track position: ambiguous, rejected (Karlsruhe aerial seed 30 started
  // two lanes off, 8.9 m across the road, from the row's member nearest the prior).
  double ridge_max_angle_rad = 0.35;
};

void validateReacquisitionConfig(const ReacquisitionConfig& config);

struct ReacquisitionResult {
  bool accepted = false;
  bool along_track_free = false;  // a ridge: only across-track and yaw were corrected
  Pose2 correction;               // ΔT: x = x̄ ⊕ ΔT (vehicle frame of x̄)
  double best_score = 1.0;        // s* of the coarse scan
  double runner_up_score = 1.0;   // best score of a hypothesis distinct from the best
  double extent_m = 0.0;          // E used
  std::size_t points = 0;         // stacked points scored
  std::size_t hypotheses = 0;     // scored (both levels and the fine scan)
  std::size_t seeds = 0;          // level-1 hypotheses near the best (≤ max_seeds refined)
  std::string reason;             // why it was (not) accepted
};

/// `points`: the stacked submap in the vehicle frame of `predicted` (world pose).
/// `field`: reused buffer. Bounded by max_hypotheses.
ReacquisitionResult reacquire(const std::vector<DalmrPoint>& points, const LaneMap& map,
                              const Pose2& predicted, double extent_m,
                              const ReacquisitionConfig& config, DistanceField& field);

}  // namespace lanegeo::core
