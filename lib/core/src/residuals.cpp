#include "lanegeo/core/residuals.hpp"

#include <Eigen/Cholesky>
#include <algorithm>

namespace lanegeo::core {

PointToLineResidual::PointToLineResidual(const Eigen::Vector2d& detection,
                                         const Eigen::Vector2d& landmark,
                                         const Eigen::Vector2d& normal, double sigma_m)
    : d_(detection), l_(landmark), n_(normal.normalized()), inv_sigma_(1.0 / sigma_m) {}

bool PointToLineResidual::Evaluate(double const* const* parameters, double* residuals,
                                   double** jacobians) const {
  const double* x = parameters[0];
  Eigen::Matrix<double, 2, 3> de;
  const Eigen::Vector2d e = landmarkError(d_, l_, x, std::cos(x[2]), std::sin(x[2]), &de);
  residuals[0] = inv_sigma_ * n_.dot(e);  // Eq. 1, normal component
  if (jacobians != nullptr && jacobians[0] != nullptr) {
    jacobians[0][0] = inv_sigma_ * n_.x();
    jacobians[0][1] = inv_sigma_ * n_.y();
    jacobians[0][2] = inv_sigma_ * n_.dot(de.col(2));  // n · (dR/dθ d)
  }
  return true;
}

PointToPointResidual::PointToPointResidual(const Eigen::Vector2d& detection,
                                           const Eigen::Vector2d& landmark,
                                           const Eigen::Matrix2d& covariance_world)
    : d_(detection), l_(landmark), sqrt_info_(sqrtInformation(covariance_world)) {}

bool PointToPointResidual::Evaluate(double const* const* parameters, double* residuals,
                                    double** jacobians) const {
  const double* x = parameters[0];
  Eigen::Matrix<double, 2, 3> j;
  const Eigen::Vector2d e = landmarkError(d_, l_, x, std::cos(x[2]), std::sin(x[2]), &j);  // Eq. 1
  const Eigen::Vector2d r = sqrt_info_ * e;
  residuals[0] = r.x();
  residuals[1] = r.y();
  if (jacobians != nullptr && jacobians[0] != nullptr) {
    const Eigen::Matrix<double, 2, 3> wj = sqrt_info_ * j;
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 3; ++b) jacobians[0][a * 3 + b] = wj(a, b);  // row-major
  }
  return true;
}

OdometryResidual OdometryResidual::fromSigmas(const Eigen::Vector2d& t_ij, double yaw_ij,
                                              double sigma_t_m, double sigma_yaw_rad) {
  const double sw_t = 1.0 / sigma_t_m;                        // ω_t = 1 / σ_t²
  const double sw_r = 1.0 / (std::sqrt(2.0) * sigma_yaw_rad);  // ω_R = 1 / (2 σ_θ²)
  return OdometryResidual(t_ij, yaw_ij, sw_t, sw_r);
}

ceres::CostFunction* PosePriorResidual::create(const Eigen::Vector3d& mean,
                                               const Eigen::Matrix3d& info) {
  const Eigen::Matrix3d sym = 0.5 * (info + info.transpose());
  const Eigen::Matrix3d sqrt_info = sym.llt().matrixU();
  return new ceres::AutoDiffCostFunction<PosePriorResidual, 3, 3>(
      new PosePriorResidual(mean, sqrt_info));
}

void DcsLoss::Evaluate(double s, double rho[3]) const {
  if (s <= phi_) {
    rho[0] = s;
    rho[1] = 1.0;
    rho[2] = 0.0;
    return;
  }
  const double a = phi_ + s;
  rho[0] = 3.0 * phi_ - 4.0 * phi_ * phi_ / a;
  rho[1] = 4.0 * phi_ * phi_ / (a * a);  // = (2Φ / (Φ + s))², the DCS scale squared
  rho[2] = -8.0 * phi_ * phi_ / (a * a * a);
}

}  // namespace lanegeo::core
