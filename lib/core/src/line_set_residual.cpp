#include "lanegeo/core/line_set_residual.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "lanegeo/core/residuals.hpp"

namespace lanegeo::core {

void LineSet::add(const Eigen::Vector2d& d, const Eigen::Vector2d& l, const Eigen::Vector2d& n, double sigma_m) {
  const double w = 1.0 / sigma_m;
  Eigen::Matrix<double, 5, 1> a;
  a << n.x(), n.y(), n.dot(d), n.y() * d.x() - n.x() * d.y(), n.dot(origin_ - l);
  a *= w;
  m_.noalias() += a * a.transpose();
  ++count_;
}

Eigen::Matrix<double, 5, 5> LineSet::factor() const {
  // M = V Λ Vᵀ = SᵀS with S = Λ^½ Vᵀ; round-off may leave tiny negative eigenvalues: 0.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 5, 5>> es(m_);
  const Eigen::Matrix<double, 5, 1> root = es.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  return root.asDiagonal() * es.eigenvectors().transpose();
}

ceres::CostFunction* LineSet::create() const { return new LineSetResidual(factor(), origin_); }

bool LineSetResidual::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const double* x = parameters[0];
  const double c = std::cos(x[2]), s = std::sin(x[2]);
  Eigen::Matrix<double, 5, 1> z;
  z << x[0] - origin_.x(), x[1] - origin_.y(), c, s, 1.0;
  Eigen::Map<Eigen::Matrix<double, 5, 1>> r(residuals);
  r.noalias() = s_ * z;
  if (jacobians != nullptr && jacobians[0] != nullptr) {
    // ∂z/∂x: e₁, e₂ and (0, 0, -sin θ, cos θ, 0); row-major 5 × 3.
    Eigen::Map<Eigen::Matrix<double, 5, 3, Eigen::RowMajor>> j(jacobians[0]);
    j.col(0) = s_.col(0);
    j.col(1) = s_.col(1);
    j.col(2) = c * s_.col(3) - s * s_.col(2);
  }
  return true;
}

EndSetResidual::EndSetResidual(double cauchy_scale) {
  if (cauchy_scale > 0.0) loss_.emplace(cauchy_scale);
}

void EndSetResidual::add(const Eigen::Vector2d& d, const Eigen::Vector2d& l, const Eigen::Matrix2d& covariance) {
  ends_.push_back({d, l, sqrtInformation(covariance)});  // as PointToPointResidual
}

namespace {

/// Lower-triangular L with L Lᵀ = G for a positive semi-definite G: a pivot at or below
/// round-off is taken as zero with its column (its off-diagonal entries are then zero too,
/// up to the same round-off).
Eigen::Matrix4d semidefiniteCholesky(const Eigen::Matrix4d& g) {
  Eigen::Matrix4d l = Eigen::Matrix4d::Zero();
  const double tiny = 1e-13 * std::max(g.diagonal().maxCoeff(), 1e-300);
  for (int k = 0; k < 4; ++k) {
    const double d = g(k, k) - l.row(k).head(k).squaredNorm();
    if (d <= tiny) continue;  // column k stays zero
    l(k, k) = std::sqrt(d);
    for (int i = k + 1; i < 4; ++i) l(i, k) = (g(i, k) - l.row(i).head(k).dot(l.row(k).head(k))) / l(k, k);
  }
  return l;
}

}  // namespace

bool EndSetResidual::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const double* x = parameters[0];
  const double c = std::cos(x[2]), s = std::sin(x[2]);
  Eigen::Matrix4d g = Eigen::Matrix4d::Zero();  // [[H, g], [gᵀ, cost]] (header)
  for (const End& k : ends_) {
    Eigen::Matrix<double, 2, 3> de;
    const Eigen::Vector2d r = k.sqrt_info * landmarkError(k.d, k.l, x, c, s, &de);  // Eq. 1
    Eigen::Matrix<double, 2, 4> jr;  // [J r]
    jr.leftCols<3>() = k.sqrt_info * de;
    jr.col(3) = r;
    const double sq = r.squaredNorm();
    double rho[3] = {sq, 1.0, 0.0};
    if (loss_) loss_->Evaluate(sq, rho);
    g.noalias() += rho[1] * jr.transpose() * jr;
    g(3, 3) += rho[0] - rho[1] * sq;  // the cost is ρ(s), not ρ'(s)·s
  }
  const Eigen::Matrix4d f = semidefiniteCholesky(g).transpose();  // FᵀF = G
  Eigen::Map<Eigen::Matrix<double, 4, 1>> r(residuals);
  r = f.col(3);
  if (jacobians != nullptr && jacobians[0] != nullptr) {
    Eigen::Map<Eigen::Matrix<double, 4, 3, Eigen::RowMajor>> j(jacobians[0]);
    j = f.leftCols<3>();
  }
  return true;
}

}  // namespace lanegeo::core
