// Gauss-Newton normal equations of the window's factors, accumulated directly from each
// factor's residual and Jacobian at the current estimate, without building a Ceres problem:
// the published covariance (the newest pose's block of H⁻¹) and the marginalisation of the
// frame that leaves the window (WindowGraph::updateCovariance, marginalizeOldest). The
// residuals are those of residuals.hpp (Eqs. 1-2 and ours), the robust losses applied as
// Ceres applies them when it evaluates a problem (Triggs' correction: the whitened residual
// r and Jacobian J of a block with s = ‖r‖² become √ρ'·r / (1 - α) and √ρ'·(I - α r rᵀ / s)·J
// with α = 1 - √(1 + 2 s ρ'' / ρ'), and plainly √ρ'·r, √ρ'·J where ρ'' ≤ 0), so H and b are
// those of Problem::Evaluate up to rounding; so is the cost. The window's own solver
// (window_graph_dense.cpp) iterates on them. Internal to lib/core.
#pragma once

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "lanegeo/core/residuals.hpp"
#include "lanegeo/core/window_graph.hpp"

namespace lanegeo::core::detail {

/// H = J̃ᵀJ̃ and b = J̃ᵀr̃ over the pose blocks 0..n-1 (3 columns each), in the caller's
/// buffers (kept between uses: no allocation while n stays the same).
class NormalEquations {
 public:
  /// Zeroes h (3n × 3n) and, when `b` is given, b (3n); when `cost` is given, it is set to
  /// the cost ½ Σ ρ(‖r‖²) of what is added (½ ‖r‖² without a loss), as Ceres defines it.
  NormalEquations(Eigen::Index blocks, Eigen::MatrixXd& h, Eigen::VectorXd* b, double* cost = nullptr);

  /// A block of R whitened residuals over the pose blocks `blocks` (Jacobian R × 3·NB),
  /// with `loss` (nullptr: none) applied.
  template <int R, int NB>
  void add(const Eigen::Matrix<double, R, 1>& r, const Eigen::Matrix<double, R, 3 * NB>& j,
           const std::array<Eigen::Index, NB>& blocks, const ceres::LossFunction* loss);
  /// A Gaussian prior on one pose: r = L e, e = x - mean with the yaw wrapped, LᵀL = info.
  void addPosePrior(Eigen::Index block, const Eigen::Vector3d& mean, const Eigen::Matrix3d& info,
                    const Eigen::Vector3d& x);
  /// While set, every term added to H is also added to `other`'s H (nullptr: none): a factor
  /// evaluated once for two sums.
  void mirror(NormalEquations* other) { mirror_ = other; }

 private:
  Eigen::MatrixXd& h_;
  Eigen::VectorXd* b_;
  double* cost_;
  NormalEquations* mirror_ = nullptr;
};

/// What the published covariance's sandwich H⁻¹ M H⁻¹ needs of the landmarks besides H
/// (WindowGraph::updateCovariance): into `m` the spread the solve's weights give the noise
/// Σ_r = f Σ_s, M = Σ w² J̃ᵀ (L Σ_r Lᵀ) J̃ = Σ w² f J̃ᵀ J̃ (J̃ = L J the solve's whitened
/// Jacobian, LᵀL = Σ_s⁻¹, w = ρ' of the solve's loss at its residual, 1 without one;
/// root_scale = √f); and each landmark on a map feature that may be drawn off into
/// `shifts` (MapShift, window_graph.hpp). A line landmark without a loss adds J̃ᵀJ̃ once,
/// into `lines`, neither into H nor into M: the caller adds `lines` to H and f · `lines` to M.
struct LandmarkSpread {
  NormalEquations& m;
  NormalEquations& lines;
  double root_scale = 1.0;
  std::vector<MapShift>& shifts;
};

/// Eq. 1 of a frame's landmarks in pose block `block` at x, each whitened by its covariance
/// Σ_s and with its loss (the solve's H and b); with `spread`, their terms of M too, from
/// the same evaluation. `line_set_added`: the frame's LineSet landmarks (inLineSet) are in
/// already (addLineSet) and only their map features are added here.
void addLandmarks(NormalEquations& ne, Eigen::Index block, const std::vector<GraphLandmark>& landmarks,
                  const WindowGraphConfig& config, const Eigen::Vector3d& x,
                  const LandmarkSpread* spread = nullptr, bool line_set_added = false);
/// A frame's LineSet landmarks as one 5-row block r = S z(x) (line_set_residual.hpp): the
/// same H, b and cost as one row per landmark, whatever their number.
void addLineSet(NormalEquations& ne, Eigen::Index block, const Eigen::Matrix<double, 5, 5>& s,
                const Eigen::Vector2d& origin, const Eigen::Vector3d& x);
/// Eq. 2 between pose blocks i and i + 1.
void addOdometry(NormalEquations& ne, Eigen::Index i, const OdometryResidual& f,
                 const Eigen::Vector3d& xi, const Eigen::Vector3d& xj);
/// The non-holonomic prior between pose blocks i and i + 1.
void addNonholonomic(NormalEquations& ne, Eigen::Index i, const NonholonomicResidual& f,
                     const Eigen::Vector3d& xi, const Eigen::Vector3d& xj);
/// The motion prior over pose blocks i, i + 1, i + 2.
void addMotionPrior(NormalEquations& ne, Eigen::Index i, const MotionPriorResidual& f,
                    const Eigen::Vector3d& xi, const Eigen::Vector3d& xj, const Eigen::Vector3d& xk);

}  // namespace lanegeo::core::detail
