// The point-to-line landmarks of one frame (Eq. 1, point-to-line form, no robust loss) as
// one Ceres residual block of five rows with the same cost, gradient and Gauss-Newton
// Hessian as one block per landmark (the window solve's cost is dominated by the number of
// residual rows and blocks, not by the maths: issue 13's profile).
//
// r_k = w_k n_kᵀ (R(θ) d_k + t - l_k) is linear in z = (x - x₀, y - y₀, cos θ, sin θ, 1):
//   r_k = a_kᵀ z,  a_k = w_k (n_x, n_y, n_kᵀ d_k, n_y d_x - n_x d_y, n_kᵀ (t₀ - l_k)),
// so Σ r_k² = zᵀ M z with M = Σ a_k a_kᵀ (5 × 5). With M = SᵀS, r = S z has ‖r‖² = Σ r_k²,
// and with J = S ∂z/∂x: JᵀJ = Σ J_kᵀ J_k and Jᵀr = Σ J_kᵀ r_k. The reference t₀ (the
// frame's first estimate) keeps z small, so M carries no large cancelling terms.
//
// EndSetResidual does the same for the marking ends of one frame (Eq. 1 as written, each
// with its Cauchy loss, window_graph.hpp), which are not linear in z: at every evaluation it
// sums their Gauss-Newton Hessian H = Σ ρ'_k J_kᵀJ_k, gradient g = Σ ρ'_k J_kᵀr_k and cost
// c = Σ ρ(s_k) (what Ceres evaluates for one block per end: its loss correction is √ρ'
// for a loss with ρ'' ≤ 0, as the Cauchy loss has) and returns four rows F = [J̃ r̃] with
// FᵀF = [[H, g], [gᵀ, c]] (a Cholesky factor; the matrix is positive semi-definite since
// ρ(s) ≥ s ρ'(s) for a concave ρ with ρ(0) = 0). Ceres' trust-region solve uses a block's
// Jacobian only through JᵀJ, Jᵀr and its column norms, and its residuals only through the
// cost, so the steps are those of one block per end.
#pragma once

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

namespace lanegeo::core {

/// Accumulates M of one frame's point-to-line landmarks.
class LineSet {
 public:
  explicit LineSet(const Eigen::Vector2d& origin = Eigen::Vector2d::Zero()) : origin_(origin) {}
  /// One landmark: r = nᵀ (R(θ) d + t - l) / σ, n unit (world), d in the vehicle frame.
  void add(const Eigen::Vector2d& detection, const Eigen::Vector2d& landmark, const Eigen::Vector2d& unit_normal,
           double sigma_m);
  std::size_t size() const { return count_; }
  const Eigen::Vector2d& origin() const { return origin_; }
  /// S with SᵀS = M (5 × 5): r = S z has ‖r‖² = Σ r_k² (see the header).
  Eigen::Matrix<double, 5, 5> factor() const;
  /// A new residual block of the landmarks added so far (Ceres takes ownership).
  ceres::CostFunction* create() const;

 private:
  Eigen::Vector2d origin_;
  Eigen::Matrix<double, 5, 5> m_ = Eigen::Matrix<double, 5, 5>::Zero();
  std::size_t count_ = 0;
};

/// r = S z(x) (see the header), 5 residuals on one pose block (x, y, θ).
class LineSetResidual final : public ceres::SizedCostFunction<5, 3> {
 public:
  LineSetResidual(const Eigen::Matrix<double, 5, 5>& s, const Eigen::Vector2d& origin) : s_(s), origin_(origin) {}
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  Eigen::Matrix<double, 5, 5> s_;
  Eigen::Vector2d origin_;
};

/// The marking ends of one frame: r_k = L_k (R(θ) d_k + t - l_k), L_kᵀL_k = Σ_k⁻¹, each with
/// a Cauchy loss of scale `cauchy_scale` (whitened units; ≤ 0: none). 4 residuals on one
/// pose block (x, y, θ).
class EndSetResidual final : public ceres::SizedCostFunction<4, 3> {
 public:
  explicit EndSetResidual(double cauchy_scale);
  /// One end: detection d (vehicle frame), map end l and its covariance Σ (world).
  void add(const Eigen::Vector2d& detection, const Eigen::Vector2d& landmark, const Eigen::Matrix2d& covariance);
  std::size_t size() const { return ends_.size(); }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  struct End {
    Eigen::Vector2d d, l;
    Eigen::Matrix2d sqrt_info;
  };
  std::vector<End> ends_;
  std::optional<ceres::CauchyLoss> loss_;
};

}  // namespace lanegeo::core
