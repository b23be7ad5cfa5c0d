// DC-SAC, distance-compatible sample consensus (paper Sec. IV-B), searching corrections ΔT
// of the predicted pose x̄ inside the search area Φ_i (vehicle frame of x̄).
//
// Per hypothesis: sample a pair of detection points (d_a, d_b) at least min_pair_distance
// apart (preferring non-parallel tangents, which fix all three DoF); the map candidates
// for each are the local-map points inside the disc that Φ_i allows around x̄·d (grid
// query), with a compatible tangent (|angle| ≤ θ_max + tol, direction-free) and DA-LMR Δα;
// a map pair (l_a, l_b) is distance compatible when | ‖l_a - l_b‖ - ‖d_a - d_b‖ | ≤ tol in
// the 3-D DA-LMR space of Eq. 6. The 2-point Procrustes solution in closed form gives ΔT
// (yaw from atan2 of cross and dot: sign-safe). Hypotheses outside Φ_i are discarded.
//
// Score (lower is better): truncated squared DA-LMR distance of a fixed random subset of
// detection points to their nearest map point, Σ min(e², τ²) / (n τ²) ∈ [0, 1]; a far
// outlier costs at most τ², so it cannot dominate. Scoring stops early once the partial
// sum exceeds the best full sum (exact: it cannot win any more). The identity ΔT is always
// scored first, so DC-SAC never returns something worse than NN by its own score.
// Adaptive stop (ours, the classic RANSAC confidence rule adapted to DC-SAC's sampling):
// hypothesis s is right when both detection points are inliers (w², w = the best
// hypothesis's inlier share of the scoring subset) and both map points are the right
// candidates (1/(|C_a|·|C_b|), C_b the distance-compatible ones); the chance that none of
// the pairs drawn was right is Π(1 - w² u_s) ≤ exp(-w² Σ u_s), u_s = 1/(|C_a||C_b|), so
// sampling stops once w² Σ u_s ≥ -ln(1 - stop_confidence). A pair drawn whose hypothesis
// lies outside Φ_i counts too: it was not the right one (the right ΔT is inside Φ_i). A small Φ (tracking on a
// straight road: a few candidates per point) stops after tens of hypotheses; a wide Φ
// (hundreds of candidates) still runs to max_hypotheses.
// The winner is refined by damped Gauss-Newton on the point-to-line errors of its inliers
// (kept only if it stays inside Φ_i and does not worsen the score).
// Φ_i = 0 reduces exactly to NN radius association at ΔT = identity (no sampling, no refit).
#pragma once

#include <cstdint>
#include <vector>

#include "lanegeo/core/local_map.hpp"
#include "lanegeo/core/random.hpp"
#include "lanegeo/core/search_area.hpp"
#include "lanegeo/core/se2.hpp"

namespace lanegeo::core {

struct DcSacConfig {
  double search_x_m = 5.0;                 // Φ x_max (vehicle frame, m); paper: 5 m
  double search_y_m = 5.0;                 // Φ y_max (m); paper: 5 m
  double search_yaw_rad = 0.2;             // Φ θ_max (rad); paper: 0.2 rad
  double inlier_threshold_m = 0.3;         // τ: DA-LMR distance of inliers / NN radius (m)
  double pair_tolerance_m = 0.3;           // distance-compatibility tolerance (m)
  double min_pair_distance_m = 3.0;        // detection pairs closer than this are not used (m)
  double tangent_tolerance_rad = 0.15;     // added to θ_max in the tangent test (rad)
  // Scoring and association (ours, not the paper's): a detection point only matches a map
  // point whose tangent lies within this angle of its own at the hypothesis (direction-free,
  // rad). π/2 (the baselines): any tangent, as in the paper.
  double association_max_angle_rad = 0.5;
  std::size_t max_hypotheses = 400;        // hard bound on scored hypotheses per frame
  std::size_t map_pairs_per_sample = 6;    // map pairs tried per sampled detection pair
  std::size_t max_candidates_per_point = 256;  // map candidates kept per detection point
  std::size_t score_points = 64;           // detection points in the scoring subset
  // Adaptive stop (above): confidence that a right hypothesis was drawn; 0: off (always
  // max_hypotheses, the paper's fixed count). stop_min_pairs: map pairs drawn (scored or
  // outside Φ) before it may stop.
  double stop_confidence = 0.99999;
  std::size_t stop_min_pairs = 16;
  std::size_t refit_iterations = 4;        // Gauss-Newton iterations of the refit
  // Stop sampling after this (ms); 0 (default): no wall-clock limit. max_hypotheses is the
  // working bound. A wall-clock limit makes the result depend on how busy the machine is:
  // a 1.5 ms budget made two replays of one drive differ by metres under load, and even
  // 20 ms was hit on a loaded 2-core host (two runs differed by centimetres), so it is off
  // unless a deployment asks for it.
  double time_budget_ms = 0.0;
  SearchArea maxArea() const { return {search_x_m, search_y_m, search_yaw_rad}; }
};

/// A detection point associated with the map under ΔT*.
struct Association {
  std::uint32_t detection = 0;  // index into the detection DA-LMR points
  std::uint32_t map_point = 0;  // index into LaneMap::points()
  Eigen::Vector2d landmark = Eigen::Vector2d::Zero();  // foot point on the map marking, world
  Eigen::Vector2d normal = Eigen::Vector2d::UnitY();   // unit normal of the map marking, world
  double distance_m = 0.0;                             // DA-LMR distance under ΔT* (m)
};

struct DcSacResult {
  Pose2 correction;  // ΔT*: x = x̄ ⊕ ΔT* (vehicle frame of x̄)
  std::vector<Association> associations;
  std::size_t inliers = 0;           // = associations.size()
  double score = 1.0;                // normalised truncated score of ΔT* over all points
  std::size_t hypotheses_tried = 0;  // scored hypotheses, identity included
  std::size_t pairs_drawn = 0;       // map pairs drawn (scored or outside Φ_i)
  bool stopped_confident = false;    // the adaptive stop ended the search
  bool refined = false;              // the least-squares refit was kept
  bool time_budget_hit = false;
  bool at_search_bound = false;      // some |ΔT*| component ≥ 95 % of its Φ_i bound
  double search_ms = 0.0;            // wall time of sampling and scoring (ms)
  double refit_ms = 0.0;             // wall time of the final associations and refit (ms)
};

/// Buffers runDcSac reuses between frames (no allocation once they have grown).
struct DcSacWorkspace {
  std::vector<std::uint32_t> subset, cand_a, cand_b, compatible;
  std::vector<Association> refit_assoc;
};

/// `detections`: DA-LMR points in the vehicle frame. `rng`: the caller's seeded engine.
/// `workspace`: the caller's buffers (the overload without one makes its own).
DcSacResult runDcSac(const std::vector<DalmrPoint>& detections, const LocalMap& local_map,
                     const Pose2& predicted, const SearchArea& area, const DcSacConfig& config,
                     Xoshiro256ss& rng, DcSacWorkspace& workspace);
DcSacResult runDcSac(const std::vector<DalmrPoint>& detections, const LocalMap& local_map,
                     const Pose2& predicted, const SearchArea& area, const DcSacConfig& config,
                     Xoshiro256ss& rng);
/// The same into `result` (every field set anew; its associations' capacity is reused).
void runDcSac(const std::vector<DalmrPoint>& detections, const LocalMap& local_map, const Pose2& predicted,
              const SearchArea& area, const DcSacConfig& config, Xoshiro256ss& rng, DcSacWorkspace& workspace,
              DcSacResult& result);

/// NN radius association of all detection points under world pose `pose` (used by DC-SAC
/// for its final associations and by Φ = 0). A map point whose tangent makes |cos| below
/// `min_abs_cos` with the detection's (at `pose`) is not a candidate (0: any tangent).
std::vector<Association> associateNearest(const std::vector<DalmrPoint>& detections,
                                          const LocalMap& local_map, const Pose2& pose,
                                          double threshold_m, double* truncated_score,
                                          double min_abs_cos = 0.0);
/// The same into `out` (cleared first; its capacity is reused).
void associateNearest(const std::vector<DalmrPoint>& detections, const LocalMap& local_map,
                      const Pose2& pose, double threshold_m, double* truncated_score,
                      double min_abs_cos, std::vector<Association>& out);

/// cos(association_max_angle_rad), or 0 (any tangent) from π/2 on.
double associationMinAbsCos(const DcSacConfig& config);

/// Closed-form 2-point rigid transform mapping (d_a, d_b) onto (l_a, l_b) (same frame).
Pose2 twoPointTransform(const Eigen::Vector2d& d_a, const Eigen::Vector2d& d_b,
                        const Eigen::Vector2d& l_a, const Eigen::Vector2d& l_b);

}  // namespace lanegeo::core
