// Sliding-window pose graph (paper Eqs. 1-3) over the last N frames, solved by our own
// Levenberg-Marquardt on its dense normal equations (graph.solver, window_graph_dense.cpp:
// no allocation per solve) or, as before, with Ceres.
// Factors: landmark residuals (Eq. 1, per associated detection point), odometry residuals
// between consecutive frames (Eq. 2), and one prior on the oldest pose. When a frame leaves
// the window it is marginalised (Schur complement of its own factors onto the next pose,
// first order at the current estimate), so its information stays as that prior: no jump at
// the window boundary. Every frame also has a weak absolute prior at its odometry pose
// (see absolute_prior_sigma_xy_m). The very first frame's prior is the odometry pose with the
// odometry's global uncertainty (it anchors the gauge until landmarks do).
//
// Robust losses. The DC-SAC associations get the preset's `robust_loss` (none for the full
// method: DC-SAC has already rejected the outliers). A marking end (point_to_point, see
// marking_ends.hpp) gets a Cauchy loss in every preset, ρ(s) = a² log(1 + s / a²) on the
// squared whitened residual s, a = end_cauchy_scale_sigma: an end can be wrong in ways the
// frame cannot tell (an occlusion cut near a map end of the same direction), and one
// wrong end among the few of a window would otherwise pull the along-track position by its
// full share. GNC-TLS weights the associations only; the ends keep their own loss.
// convex_relaxation: an inlier selector (window_inliers.hpp, lib/relax) decides binary
// weights and the start of the solve from the whole window; the solve is least squares.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "lanegeo/core/robust_losses.hpp"
#include "lanegeo/core/se2.hpp"
#include "lanegeo/core/slot_ring.hpp"
#include "lanegeo/core/window_inliers.hpp"

namespace ceres {
class CostFunction;
class Problem;
}

namespace lanegeo::core {

namespace detail {
class NormalEquations;
struct LandmarkSpread;
/// A landmark's map feature (GraphLandmark::map_offset_sigma_m) as the published covariance
/// needs it: `response` is the solve's gradient response to a shift δ of the feature,
/// w · J̃ᵀ ∂r̃/∂δ (3 × 2; a line's offset along its normal, the second column zero; an
/// end's shift in x and y), in pose block `block`. Features with equal keys are one.
struct MapShift {
  std::uint64_t key = 0;  // a line: its map marking; an end: its map position
  Eigen::Index block = 0;
  double sigma_m = 0.0;
  Eigen::Matrix<double, 3, 2> response = Eigen::Matrix<double, 3, 2>::Zero();
};
}

enum class RobustLoss { None, Huber, Dcs, GncTls, ConvexRelaxation };

/// The window's least-squares solver. DenseLm: Levenberg-Marquardt on the dense normal
/// equations of the window (3N unknowns, N ≤ a few dozen), in buffers kept between solves;
/// Ceres: a ceres::Problem built for every solve (SPARSE_NORMAL_CHOLESKY), the previous
/// form, kept for the benchmark's ratio. The same cost, so the same minimum.
enum class WindowSolver { DenseLm, Ceres };

struct WindowGraphConfig {
  // N (frames). 10 frames = 1 s at 10 Hz ≈ 10-15 m of driving: enough overlap for the
  // odometry chain to smooth per-frame association noise, small enough to solve in well
  // under a millisecond; the marginalised prior keeps the older information.
  std::size_t window_frames = 10;
  double odometry_sigma_translation_m = 0.10;  // per-frame relative translation σ (m)
  double odometry_sigma_translation_per_m = 0.005;  // + σ per metre travelled (m/m)
  double odometry_sigma_yaw_rad = 0.001;       // per-frame relative yaw σ (rad)
  double initial_sigma_xy_m = 3.0;             // prior of the first frame: odometry bias (m)
  double initial_sigma_yaw_rad = 0.02;         // prior of the first frame (rad)
  // Weak absolute prior of every frame at its odometry pose. The odometry is globally
  // biased (σ ≈ 2.5 m, correlation ≈ 90 s = 900 frames) but bounded; without this factor the
  // unobserved along-track position would random-walk with the odometry's relative error
  // forever. Per-frame σ = bias σ · √(correlation frames) so that the frames of one
  // correlation time together carry about the bias' information, not 900 times it.
  double absolute_prior_sigma_xy_m = 75.0;     // (m)
  double absolute_prior_sigma_yaw_rad = 0.2;   // (rad)
  // Motion-smoothness prior (MotionPriorResidual), ours: σ of the vehicle-frame
  // acceleration (m/s²), forward; ≤ 0 disables it. 2 m/s² covers the simulator's 1.5 /
  // 2.0 m/s² acceleration / braking bounds. Its factor on the leaving frame is dropped, not
  // marginalised (the odometry and landmark information of that frame are kept).
  double motion_prior_sigma_accel_mps2 = 2.0;
  // σ of the sideways component (m/s²); ≤ 0: the same as the forward. A car's velocity in
  // its own frame keeps pointing forward (in a steady turn it does not change at all), so
  // this can be much tighter: 0.5 m/s² holds the lateral position through frames whose
  // lines are missed or misread (README.md, "Tracking: the motion prior split").
  double motion_prior_sigma_lateral_mps2 = 0.5;
  // Non-holonomic prior (NonholonomicResidual), ours: σ of the sideways speed (m/s) of each
  // step between frames, across the mid-heading; ≤ 0 disables it. The simulator's cars
  // do not slip; a real car at its rear axle slips by a few cm/s in ordinary turns.
  double nonholonomic_sigma_mps = 0.2;
  // The sideways speed the car does have (m/s), in the published covariance only (its
  // spread, see report_residual_scale): the solve's σ above is looser, so that one misread
  // frame does not stiffen the chain, and counted as the car's true slip it made the
  // covariance across the road 1.3x too wide on the HD-style drives (lateral NEES 0.2-0.4).
  // A car at its rear axle slips by a few cm/s in ordinary driving. At most
  // nonholonomic_sigma_mps; 0: none.
  double nonholonomic_report_sigma_mps = 0.05;
  bool point_to_line = true;                   // Eq. 1 projected on the marking normal
  std::size_t max_landmarks_per_frame = 40;    // associations kept per frame (subsampled)
  RobustLoss robust_loss = RobustLoss::None;
  double huber_delta_sigma = 2.0;              // Huber threshold (whitened units)
  double dcs_phi = 1.0;                        // DCS Φ (whitened squared units)
  double gnc_noise_bound_sigma = 3.0;          // GNC-TLS c̄ (whitened units)
  // GNC schedule (gnc_tls.hpp): μ ← μ · gnc_mu_factor from μ₀ until gnc_final_mu, then TLS
  // itself; the number of stages follows from μ₀ (bounded by kGncMaxStages). 100: the
  // surrogate differs from TLS only for residuals within ±1 % of c̄².
  double gnc_final_mu = 100.0;
  double gnc_mu_factor = 1.4;                  // μ ← μ · factor per outer iteration
  // Cauchy scale of the marking-end landmarks (whitened units, every preset); ≤ 0: no loss.
  // 3: an end 3 σ off keeps half its weight, one 30 σ off 1 %.
  double end_cauchy_scale_sigma = 3.0;
  // The point-to-line landmarks of a frame as one 5-row residual block of the same cost,
  // gradient and Gauss-Newton Hessian (LineSet, line_set_residual.hpp) when no robust loss
  // applies to them, and (Ceres) its marking ends as one 4-row block (EndSetResidual,
  // every preset); false: one block per landmark (the previous form, kept for the
  // benchmark). The dense solver, the marginalisation and the covariance take the 5-row
  // block too (addLineSet), built once per frame.
  bool compress_line_landmarks = true;
  // The published covariance is the sandwich H⁻¹ M H⁻¹ of the newest pose: H the solve's
  // information at the solution, M the spread its weights give the noise the landmarks have
  // (window_normal_equations.hpp, LandmarkSpread), plus σ_m² u uᵀ per map feature drawn
  // off by σ_m for every landmark matched to it (GraphLandmark::map_offset_sigma_m, u the
  // newest pose's response to that offset). The landmarks' noise is their covariance Σ_s
  // times f = max(report_residual_scale_floor, median(r²) / 0.455), r the whitened
  // point-to-line residuals of the newest frame at the solution (at least 10 of them; 0.455
  // is the median of χ²₁, so f is 1 when they are as large as Σ_s says; the median, so that
  // wrong associations do not count); false: f = 1. Σ_s of Eq. 12 holds the spread of the
  // recent corrections, which is mostly the prior's frame-to-frame jitter: on an exact map
  // the residuals are 0.4-0.6 of it. A map drawn worse (Karlsruhe aerial: 0.12 m RMS at the
  // true pose against 0.07 m on the generated maps) raises f. When the noise is what the
  // solve assumes (f = 1, no map offsets, the non-holonomic σ's equal), the sandwich is H⁻¹.
  bool report_residual_scale = true;
  double report_residual_scale_floor = 0.25;  // lowest f (README.md, "the sandwich")
  WindowSolver solver = WindowSolver::DenseLm;
  int max_iterations = 6;                      // solver iterations (steps tried) per solve
  // Time limit per solve (s); 0 (default): none. max_iterations is the working bound;
  // a time limit makes the solution depend on the machine's load (see
  // DcSacConfig::time_budget_ms), so it is off unless a deployment asks for it.
  double max_solver_time_s = 0.0;
};

/// One associated detection point as the graph sees it.
struct GraphLandmark {
  Eigen::Vector2d detection = Eigen::Vector2d::Zero();  // vehicle frame (m)
  Eigen::Vector2d landmark = Eigen::Vector2d::Zero();   // map foot point, world (m)
  Eigen::Vector2d normal = Eigen::Vector2d::UnitY();    // marking normal, world (unit)
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity() * 0.01;  // Σ_ik, world (m²)
  double gnc_weight = 1.0;  // GNC-TLS weight, [0, 1]; convex_relaxation: 0 or 1
  std::uint32_t map_marking = 0;  // the map marking (LaneMap polyline) it was matched to
  bool point_to_point = false;  // a marking end: Eq. 1 as written even when point_to_line,
                                // with the end's Cauchy loss
  // How far the map feature it was matched to may be drawn off (m; 0: exactly), in the
  // published covariance only: the same offset for every landmark on that feature, in every
  // frame of the window (a short marking: along its normal, grouped by map_marking; a
  // marking end: in x and y, grouped by the end's map position). The solve leaves it out:
  // weighing it in measured worse (marking_ends.hpp, position_sigma_m).
  double map_offset_sigma_m = 0.0;
};

struct GraphSolveSummary {
  int iterations = 0;
  std::size_t gnc_outer_iterations = 0;
  double final_cost = 0.0;
  std::size_t landmark_residuals = 0;
  bool usable = false;  // Ceres returned a usable solution
  // convex_relaxation only: the selector's result (window_inliers.hpp).
  bool relaxation_usable = false;
  std::size_t relaxed_correspondences = 0;
  double relaxation_eigenvalue_ratio = 0.0;  // λ₂ / λ₁: 0 = tight
  double solve_ms = 0.0;       // wall time of the solve(s) (ms)
  double covariance_ms = 0.0;  // wall time of the newest pose's covariance (ms)
};

namespace detail {
/// The robust loss of a landmark in every preset (the header's "Robust losses") as a value:
/// the window's Ceres problem borrows it, the normal equations of the covariance and of the
/// marginalisation evaluate it (window_normal_equations.hpp). No allocation.
class LandmarkLoss {
 public:
  LandmarkLoss(const GraphLandmark& lm, const WindowGraphConfig& config);
  /// nullptr when the landmark has no loss.
  ceres::LossFunction* get();
  const ceres::LossFunction* get() const { return const_cast<LandmarkLoss*>(this)->get(); }

 private:
  std::optional<ceres::CauchyLoss> cauchy_;  // at most one of these is set
  std::optional<ceres::HuberLoss> huber_;
  std::optional<DcsLoss> dcs_;
  std::optional<WeightedLoss> weighted_;
};

/// The losses a solve's problem borrows, one per landmark block: capacity kept between
/// solves (no allocation in steady state); a copy of the graph starts with none.
struct LossScratch {
  LossScratch() = default;
  LossScratch(const LossScratch&) {}
  LossScratch& operator=(const LossScratch&) { return *this; }
  std::vector<LandmarkLoss> losses;
};
}  // namespace detail

/// Squared whitened residual of one landmark at pose x (x, y, θ), no loss applied: the
/// maths of PointToLineResidual / PointToPointResidual (Eq. 1), evaluated directly.
double landmarkResidualSq(const GraphLandmark& lm, bool point_to_line, const Eigen::Vector3d& x);

class WindowGraph {
 public:
  explicit WindowGraph(const WindowGraphConfig& config = {}) : config_(config) {}

  /// Appends a frame: its odometry pose (for Eq. 2), the initial estimate, its landmarks.
  /// Marginalises the oldest frame first when the window is full.
  void addFrame(double stamp, const Pose2& odometry, const Pose2& initial_estimate,
                const std::vector<GraphLandmark>& landmarks);
  GraphSolveSummary solve();

  Pose2 newestPose() const;
  Pose2 pose(std::size_t k) const;  // 0 = oldest
  /// The landmarks of frame k (0 = oldest) with their current GNC weights.
  const std::vector<GraphLandmark>& landmarksOf(std::size_t k) const { return frames_[k].landmarks; }
  Eigen::Matrix3d newestCovariance() const { return newest_covariance_; }
  std::size_t size() const { return frames_.size(); }
  /// Moves every pose by the world transform `correction` (left composition), drops the
  /// landmarks of the frames already in the window (their associations were made at the
  /// old poses) and re-anchors the prior's mean at the moved oldest pose (its information
  /// rotated with the correction). Used for relocalisation, re-acquisition, warm starts.
  void applyCorrection(const Pose2& correction);
  /// The gauge prior at `mean` with `covariance` (x, y, θ; world) instead of the first
  /// frame's odometry pose with initial_sigma_*: a track started from a given pose
  /// (Localizer::reinitialise). Only while the window holds one frame (else ignored); a
  /// covariance that is not positive definite keeps the initial_sigma_* information.
  void setGaugePrior(const Pose2& mean, const Eigen::Matrix3d& covariance);
  void clear();
  /// The inlier selector of graph.robust_loss = convex_relaxation (required by it; solve()
  /// throws std::logic_error without one). Kept across clear().
  void setInlierSelector(std::shared_ptr<WindowInlierSelector> selector) { selector_ = std::move(selector); }

 private:
  // A frame's Ceres blocks that stay as they are while it is in the window, built at its
  // first solve (window_graph_problem.cpp) and shared by copies of the graph (immutable):
  // its absolute prior, its landmarks (the compressed sets, and one block per landmark the
  // sets do not take, in landmark order), the odometry from the frame before and the
  // motion prior over the two frames before and this one.
  struct Blocks {
    bool built = false;
    std::shared_ptr<ceres::CostFunction> absolute, lines, ends, odometry_in, motion_in, sideways_in;
    std::vector<std::shared_ptr<ceres::CostFunction>> single;
  };
  // The frame's LineSet landmarks (line_set_residual.hpp, detail::inLineSet) as the dense
  // normal equations take them: r = S z, built once when the frame is added.
  struct LineFactor {
    bool valid = false;
    Eigen::Matrix<double, 5, 5> s = Eigen::Matrix<double, 5, 5>::Zero();
    Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  };
  struct Frame {
    double stamp = 0.0;
    Pose2 odometry;
    Eigen::Vector3d x = Eigen::Vector3d::Zero();  // estimate (x, y, θ), θ unwrapped
    std::vector<GraphLandmark> landmarks;
    Blocks blocks;
    LineFactor lines;
  };
  void buildBlocks(std::size_t k);
  void marginalizeOldest();
  double solveOnce(int* iterations, bool* usable);
  double solveCeres(int* iterations, bool* usable);
  double solveDense(int* iterations, bool* usable);
  /// Every factor of the window at the current estimates into `ne`: the gauge prior, each
  /// frame's absolute prior and landmarks, the odometry, non-holonomic and motion priors
  /// between frames; with `spread` (the published covariance's, updateCovariance), also
  /// their terms of M (window_normal_equations.hpp, LandmarkSpread).
  void accumulateWindow(detail::NormalEquations& ne, const detail::LandmarkSpread* spread = nullptr) const;
  void solveGnc(GraphSolveSummary& summary);
  void solveSelected(GraphSolveSummary& summary);
  void addWindowFactors(ceres::Problem& problem);
  void updateCovariance();
  /// The line landmarks' residual scale at the solution (see report_residual_scale).
  double residualScale();

  WindowGraphConfig config_;
  SlotRing<Frame> frames_;  // oldest first; slots reused (no allocation per frame)
  Eigen::Vector3d prior_mean_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d prior_info_ = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d newest_covariance_ = Eigen::Matrix3d::Identity();
  std::vector<double> scratch_r2_;  // squared whitened line residuals (residualScale)
  std::vector<detail::MapShift> scratch_shifts_;  // map features of the window's landmarks
  /// σ_m² u uᵀ per map feature into the newest pose's covariance c (report_residual_scale).
  void addSharedMapOffsets(Eigen::Matrix3d& c);
  std::shared_ptr<WindowInlierSelector> selector_;
  // Per-solve buffers, kept to spare their allocations: the losses the solve's problem
  // borrows (reserved before the problem is built: the problem points into it), and H, b
  // of the covariance and the marginalisation.
  detail::LossScratch losses_;
  std::shared_ptr<ceres::CostFunction> gauge_;  // the prior on the oldest pose, per solve
  Eigen::MatrixXd scratch_h_, scratch_m_, scratch_lines_;
  Eigen::VectorXd scratch_b_;
  // The dense solver's buffers (solveDense) and the covariance's right-hand side / solution.
  struct DenseScratch {
    Eigen::MatrixXd h, h_trial, damped, rhs, cols, spread;
    Eigen::VectorXd b, b_trial, delta, hd, x_saved;
    Eigen::LLT<Eigen::MatrixXd> llt;
    Eigen::LDLT<Eigen::MatrixXd> ldlt;
  };
  DenseScratch dense_;
};

}  // namespace lanegeo::core
