// Ceres residuals of the sliding-window graph (paper Eqs. 1-3). A pose block is the array
// (x, y, θ) in the world frame (m, m, rad).
#pragma once

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "lanegeo/core/robust_losses.hpp"

namespace lanegeo::core {

/// Eq. 1's error e = R(θ) d + t - l at the pose x = (x, y, θ), with c = cos θ and s = sin θ
/// given (one rotation for all of a frame's landmarks); `de`, when given: ∂e / ∂(x, y, θ).
/// Every landmark residual below and the window's normal equations evaluate it.
inline Eigen::Vector2d landmarkError(const Eigen::Vector2d& d, const Eigen::Vector2d& l, const double* x,
                                     double c, double s, Eigen::Matrix<double, 2, 3>* de = nullptr) {
  const Eigen::Vector2d rd(c * d.x() - s * d.y(), s * d.x() + c * d.y());
  if (de != nullptr) *de << 1.0, 0.0, -rd.y(), 0.0, 1.0, rd.x();
  return rd + Eigen::Vector2d(x[0], x[1]) - l;
}
/// L with LᵀL = Ω = Σ⁻¹ (upper triangular): the whitening of the point-to-point form.
inline Eigen::Matrix2d sqrtInformation(const Eigen::Matrix2d& covariance) {
  return Eigen::Matrix2d(covariance.inverse()).llt().matrixU();
}
/// σ of the point-to-line form: √(nᵀ Σ n) for the unit normal n, at least 1e-4 m.
inline double lineSigma(const Eigen::Vector2d& unit_normal, const Eigen::Matrix2d& covariance) {
  return std::sqrt(std::max(unit_normal.dot(covariance * unit_normal), 1e-8));
}

/// Eq. 1, point-to-line form: r = nᵀ (R_i d_ik + t_i - l_ik) / σ_ik, with n the unit normal
/// of the map marking at l_ik and σ_ik² = nᵀ Σ_ik n (Σ_ik of Eq. 12, world frame). The map
/// marking is continuous, so the landmark's position along it is not observed by a single
/// detection point; this form does not invent that observation (it would pin the
/// along-track position to whatever the association pose was).
class PointToLineResidual final : public ceres::SizedCostFunction<1, 3> {
 public:
  PointToLineResidual(const Eigen::Vector2d& detection, const Eigen::Vector2d& landmark,
                      const Eigen::Vector2d& normal, double sigma_m);
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  Eigen::Vector2d d_, l_, n_;
  double inv_sigma_;
};

/// Eq. 1 as written: r = L (R_i d_ik + t_i - l_ik), LᵀL = Ω_ik = Σ_ik⁻¹ (world frame).
class PointToPointResidual final : public ceres::SizedCostFunction<2, 3> {
 public:
  PointToPointResidual(const Eigen::Vector2d& detection, const Eigen::Vector2d& landmark,
                       const Eigen::Matrix2d& covariance_world);
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  Eigen::Vector2d d_, l_;
  Eigen::Matrix2d sqrt_info_;
};

/// Eq. 2 between consecutive frames i, j (6 residuals):
///   √ω_t (R_iᵀ (t_j - t_i) - t̂_ij)       (2)
///   √ω_R vec(R_iᵀ R_j - R̂_ij)            (4, Frobenius norm)
/// with (t̂_ij, R̂_ij) the odometry's relative motion. ‖R(a) - R(b)‖_F² = 4 (1 - cos(a - b))
/// ≈ 2 (a - b)², so ω_R = 1 / (2 σ_θ²) for a yaw standard deviation σ_θ.
struct OdometryResidual {
  OdometryResidual(const Eigen::Vector2d& t_ij, double yaw_ij, double sqrt_w_t, double sqrt_w_r)
      : t_ij_(t_ij), c_(std::cos(yaw_ij)), s_(std::sin(yaw_ij)), sw_t_(sqrt_w_t), sw_r_(sqrt_w_r) {}
  template <typename T>
  bool operator()(const T* xi, const T* xj, T* r) const {
    using std::cos;
    using std::sin;
    const T ci = cos(xi[2]), si = sin(xi[2]);
    const T dx = xj[0] - xi[0], dy = xj[1] - xi[1];
    r[0] = T(sw_t_) * (ci * dx + si * dy - T(t_ij_.x()));
    r[1] = T(sw_t_) * (-si * dx + ci * dy - T(t_ij_.y()));
    const T dyaw = xj[2] - xi[2];  // R_iᵀ R_j = R(θ_j - θ_i)
    const T c = cos(dyaw), s = sin(dyaw);
    r[2] = T(sw_r_) * (c - T(c_));
    r[3] = T(sw_r_) * (-s + T(s_));
    r[4] = T(sw_r_) * (s - T(s_));
    r[5] = T(sw_r_) * (c - T(c_));
    return true;
  }
  /// ω_t = 1 / σ_t², ω_R = 1 / (2 σ_θ²).
  static OdometryResidual fromSigmas(const Eigen::Vector2d& t_ij, double yaw_ij, double sigma_t_m,
                                     double sigma_yaw_rad);
  /// The Ceres block of f (autodiff; the problem owns it).
  static ceres::CostFunction* wrap(const OdometryResidual& f) {
    return new ceres::AutoDiffCostFunction<OdometryResidual, 6, 3, 3>(new OdometryResidual(f));
  }

 private:
  Eigen::Vector2d t_ij_;
  double c_, s_, sw_t_, sw_r_;
};

/// Motion-smoothness prior over three consecutive frames (ours, not in the paper): the
/// velocity in the vehicle frame changes by at most what the acceleration allows,
///   r = (R_jᵀ (t_k - t_j) / dt_jk - R_iᵀ (t_j - t_i) / dt_ij) / (σ_a · (dt_ij + dt_jk) / 2),
/// with σ_a = σ_long for the forward component (accelerating, braking) and σ_lat for the
/// sideways one (a car does not slip sideways: in a steady turn both velocities are the
/// same). A car cannot follow the frame-to-frame jitter of a GNSS-fused prior (here ≈ 0.12 m
/// per frame); this factor lets the window average it out, along the road where lane lines
/// carry no information and across it where they are missed.
struct MotionPriorResidual {
  MotionPriorResidual(double dt_ij, double dt_jk, double sigma_long, double sigma_lat)
      : dt_ij_(dt_ij), dt_jk_(dt_jk),
        inv_sigma_(1.0 / (sigma_long * 0.5 * (dt_ij + dt_jk))),
        inv_sigma_lat_(1.0 / (sigma_lat * 0.5 * (dt_ij + dt_jk))) {}
  template <typename T>
  bool operator()(const T* xi, const T* xj, const T* xk, T* r) const {
    using std::cos;
    using std::sin;
    const T ci = cos(xi[2]), si = sin(xi[2]), cj = cos(xj[2]), sj = sin(xj[2]);
    const T ax = xj[0] - xi[0], ay = xj[1] - xi[1], bx = xk[0] - xj[0], by = xk[1] - xj[1];
    const T vi_x = (ci * ax + si * ay) / T(dt_ij_), vi_y = (-si * ax + ci * ay) / T(dt_ij_);
    const T vj_x = (cj * bx + sj * by) / T(dt_jk_), vj_y = (-sj * bx + cj * by) / T(dt_jk_);
    r[0] = T(inv_sigma_) * (vj_x - vi_x);
    r[1] = T(inv_sigma_lat_) * (vj_y - vi_y);
    return true;
  }
  static ceres::CostFunction* wrap(const MotionPriorResidual& f) {
    return new ceres::AutoDiffCostFunction<MotionPriorResidual, 2, 3, 3, 3>(new MotionPriorResidual(f));
  }

 private:
  double dt_ij_, dt_jk_, inv_sigma_, inv_sigma_lat_;
};

/// Non-holonomic prior between consecutive frames (ours, not in the paper): a car does not
/// move sideways, so the step from frame i to frame j has no component across its heading,
///   r = (-sin θ̄ (x_j - x_i) + cos θ̄ (y_j - y_i)) / (σ_v · dt),  θ̄ = (θ_i + θ_j) / 2,
/// σ_v the sideways speed it allows (m/s). The mid-heading is the chord's direction on an
/// arc of constant curvature, so a steady turn costs nothing. The GNSS-fused prior's
/// frame-to-frame steps carry a sideways jitter (its bias' increments) that the odometry
/// factor (Eq. 2) passes on; this one holds the estimate to the direction it is heading
/// where no lane line is seen (unpainted stretches, missed markings).
struct NonholonomicResidual {
  NonholonomicResidual(double dt, double sigma_mps) : inv_sigma_(1.0 / (sigma_mps * dt)) {}
  template <typename T>
  bool operator()(const T* xi, const T* xj, T* r) const {
    using std::cos;
    using std::sin;
    const T mid = T(0.5) * (xi[2] + xj[2]);  // θ is kept continuous in the window
    r[0] = T(inv_sigma_) * (-sin(mid) * (xj[0] - xi[0]) + cos(mid) * (xj[1] - xi[1]));
    return true;
  }
  double inverseSigma() const { return inv_sigma_; }  // 1 / (σ_v · dt)
  static ceres::CostFunction* wrap(const NonholonomicResidual& f) {
    return new ceres::AutoDiffCostFunction<NonholonomicResidual, 1, 3, 3>(new NonholonomicResidual(f));
  }

 private:
  double inv_sigma_;
};

/// Gaussian prior on one pose: r = L (x - x0) with the yaw difference wrapped, LᵀL = Λ.
/// Carries the marginalised information of frames that left the window.
struct PosePriorResidual {
  PosePriorResidual(const Eigen::Vector3d& mean, const Eigen::Matrix3d& sqrt_info)
      : mean_(mean), sqrt_info_(sqrt_info) {}
  template <typename T>
  bool operator()(const T* x, T* r) const {
    using std::atan2;
    using std::cos;
    using std::sin;
    const T dyaw = atan2(sin(x[2] - T(mean_.z())), cos(x[2] - T(mean_.z())));
    const T e[3] = {x[0] - T(mean_.x()), x[1] - T(mean_.y()), dyaw};
    for (int a = 0; a < 3; ++a) {
      r[a] = T(0);
      for (int b = 0; b < 3; ++b) r[a] += T(sqrt_info_(a, b)) * e[b];
    }
    return true;
  }
  static ceres::CostFunction* create(const Eigen::Vector3d& mean, const Eigen::Matrix3d& info);

 private:
  Eigen::Vector3d mean_;
  Eigen::Matrix3d sqrt_info_;
};

}  // namespace lanegeo::core
