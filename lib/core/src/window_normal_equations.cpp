#include "window_normal_equations.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace lanegeo::core::detail {

namespace {

/// Residuals and Jacobian of an autodiff functor of residuals.hpp over NB pose blocks,
/// evaluated with Ceres' dual numbers as its AutoDiffCostFunction does.
template <int R, int NB, typename F>
void differentiate(const F& f, const std::array<const Eigen::Vector3d*, NB>& x,
                   Eigen::Matrix<double, R, 1>& r, Eigen::Matrix<double, R, 3 * NB>& j) {
  using Jet = ceres::Jet<double, 3 * NB>;
  Jet xs[NB][3];
  for (int b = 0; b < NB; ++b)
    for (int a = 0; a < 3; ++a) xs[b][a] = Jet((*x[static_cast<std::size_t>(b)])(a), 3 * b + a);
  Jet out[R];
  if constexpr (NB == 2) {
    f(xs[0], xs[1], out);
  } else {
    f(xs[0], xs[1], xs[2], out);
  }
  for (int i = 0; i < R; ++i) {
    r(i) = out[i].a;
    j.row(i) = out[i].v.transpose();
  }
}

}  // namespace

NormalEquations::NormalEquations(Eigen::Index blocks, Eigen::MatrixXd& h, Eigen::VectorXd* b, double* cost)
    : h_(h), b_(b), cost_(cost) {
  h_.setZero(3 * blocks, 3 * blocks);
  if (b_ != nullptr) b_->setZero(3 * blocks);
  if (cost_ != nullptr) *cost_ = 0.0;
}

template <int R, int NB>
void NormalEquations::add(const Eigen::Matrix<double, R, 1>& r, const Eigen::Matrix<double, R, 3 * NB>& j,
                          const std::array<Eigen::Index, NB>& blocks, const ceres::LossFunction* loss) {
  Eigen::Matrix<double, R, 1> rc = r;
  Eigen::Matrix<double, R, 3 * NB> jc = j;
  if (loss == nullptr && cost_ != nullptr) *cost_ += 0.5 * r.squaredNorm();
  if (loss != nullptr) {
    const double s = r.squaredNorm();
    double rho[3];
    loss->Evaluate(s, rho);
    if (cost_ != nullptr) *cost_ += 0.5 * rho[0];
    const double sqrt_rho1 = std::sqrt(std::max(rho[1], 0.0));
    if (s > 0.0 && rho[2] > 0.0 && rho[1] > 0.0) {  // Triggs' correction (header)
      const double alpha = 1.0 - std::sqrt(std::max(1.0 + 2.0 * s * rho[2] / rho[1], 0.0));
      jc = sqrt_rho1 * (j - (alpha / s) * r * (r.transpose() * j));
      rc = (sqrt_rho1 / (1.0 - alpha)) * r;
    } else {
      jc = sqrt_rho1 * j;
      rc = sqrt_rho1 * r;
    }
  }
  for (int p = 0; p < NB; ++p) {
    const Eigen::Index bp = 3 * blocks[static_cast<std::size_t>(p)];
    for (int q = 0; q < NB; ++q) {
      const Eigen::Index bq = 3 * blocks[static_cast<std::size_t>(q)];
      h_.block<3, 3>(bp, bq).noalias() += jc.template middleCols<3>(3 * p).transpose() *
                                          jc.template middleCols<3>(3 * q);
    }
    if (b_ != nullptr) b_->segment<3>(bp).noalias() += jc.template middleCols<3>(3 * p).transpose() * rc;
  }
}

void NormalEquations::addPosePrior(Eigen::Index block, const Eigen::Vector3d& mean,
                                   const Eigen::Matrix3d& info, const Eigen::Vector3d& x) {
  // PosePriorResidual: J = L (the wrapped yaw difference has derivative 1), so JᵀJ = LᵀL = Λ.
  const Eigen::Matrix3d sym = 0.5 * (info + info.transpose());
  h_.block<3, 3>(3 * block, 3 * block) += sym;
  if (b_ == nullptr && cost_ == nullptr) return;
  const double dyaw = std::atan2(std::sin(x.z() - mean.z()), std::cos(x.z() - mean.z()));
  const Eigen::Vector3d e(x.x() - mean.x(), x.y() - mean.y(), dyaw);
  if (b_ != nullptr) b_->segment<3>(3 * block) += sym * e;
  if (cost_ != nullptr) *cost_ += 0.5 * e.dot(sym * e);
}

LandmarkLoss::LandmarkLoss(const GraphLandmark& lm, const WindowGraphConfig& c) {
  // A marking end: its own Cauchy loss in every preset; the DC-SAC associations: the
  // preset's robust_loss (window_graph.hpp, "Robust losses").
  if (lm.point_to_point) {
    if (c.end_cauchy_scale_sigma > 0.0) cauchy_.emplace(c.end_cauchy_scale_sigma);
    return;
  }
  switch (c.robust_loss) {
    case RobustLoss::Huber:
      huber_.emplace(c.huber_delta_sigma);
      break;
    case RobustLoss::Dcs:
      dcs_.emplace(c.dcs_phi);
      break;
    case RobustLoss::GncTls:
    case RobustLoss::ConvexRelaxation:
      weighted_.emplace(&lm.gnc_weight);
      break;
    case RobustLoss::None: break;
  }
}

ceres::LossFunction* LandmarkLoss::get() {
  if (cauchy_) return &*cauchy_;
  if (huber_) return &*huber_;
  if (dcs_) return &*dcs_;
  if (weighted_) return &*weighted_;
  return nullptr;
}

void addLandmarks(NormalEquations& ne, Eigen::Index block, const std::vector<GraphLandmark>& landmarks,
                  const WindowGraphConfig& config, bool reporting, const Eigen::Vector3d& x,
                  double reporting_scale) {
  const double c = std::cos(x.z()), s = std::sin(x.z());
  for (const GraphLandmark& lm : landmarks) {
    LandmarkLoss loss(lm, config);
    const Eigen::Matrix2d cov =
        reporting ? Eigen::Matrix2d(reporting_scale * lm.covariance +
                                    lm.reported_extra_variance_m2 * Eigen::Matrix2d::Identity())
                  : lm.covariance;
    Eigen::Matrix<double, 2, 3> de;
    const Eigen::Vector2d e = landmarkError(lm.detection, lm.landmark, x.data(), c, s, &de);  // Eq. 1
    if (config.point_to_line && !lm.point_to_point) {  // PointToLineResidual
      const Eigen::Vector2d n = lm.normal.normalized();
      const double inv_sigma = 1.0 / lineSigma(n, cov);
      const Eigen::Matrix<double, 1, 1> r(inv_sigma * n.dot(e));
      const Eigen::Matrix<double, 1, 3> j = inv_sigma * n.transpose() * de;
      ne.add<1, 1>(r, j, {block}, loss.get());
      continue;
    }
    // PointToPointResidual: r = L e with LᵀL = Σ⁻¹.
    const Eigen::Matrix2d l = sqrtInformation(cov);
    const Eigen::Vector2d r = l * e;
    const Eigen::Matrix<double, 2, 3> j = l * de;
    ne.add<2, 1>(r, j, {block}, loss.get());
  }
}

void addOdometry(NormalEquations& ne, Eigen::Index i, const OdometryResidual& f,
                 const Eigen::Vector3d& xi, const Eigen::Vector3d& xj) {
  Eigen::Matrix<double, 6, 1> r;
  Eigen::Matrix<double, 6, 6> j;
  differentiate<6, 2>(f, {&xi, &xj}, r, j);
  ne.add<6, 2>(r, j, {i, i + 1}, nullptr);
}

void addNonholonomic(NormalEquations& ne, Eigen::Index i, const NonholonomicResidual& f,
                     const Eigen::Vector3d& xi, const Eigen::Vector3d& xj) {
  // Closed form (one sin, one cos): r = k (-sin m dx + cos m dy), m = (θ_i + θ_j) / 2;
  // ∂r/∂(x_i, y_i) = k (sin m, -cos m) = -∂r/∂(x_j, y_j), ∂r/∂θ_i = ∂r/∂θ_j =
  // -k (cos m dx + sin m dy) / 2. The functor is what Ceres differentiates; the unit test
  // holds the two together (window_normal_equations_test.cpp).
  const double k = f.inverseSigma(), m = 0.5 * (xi.z() + xj.z());
  const double c = std::cos(m), s = std::sin(m), dx = xj.x() - xi.x(), dy = xj.y() - xi.y();
  const Eigen::Matrix<double, 1, 1> r(k * (-s * dx + c * dy));
  const double dtheta = -0.5 * k * (c * dx + s * dy);
  Eigen::Matrix<double, 1, 6> j;
  j << k * s, -k * c, dtheta, -k * s, k * c, dtheta;
  ne.add<1, 2>(r, j, {i, i + 1}, nullptr);
}

void addMotionPrior(NormalEquations& ne, Eigen::Index i, const MotionPriorResidual& f,
                    const Eigen::Vector3d& xi, const Eigen::Vector3d& xj, const Eigen::Vector3d& xk) {
  Eigen::Matrix<double, 2, 1> r;
  Eigen::Matrix<double, 2, 9> j;
  differentiate<2, 3>(f, {&xi, &xj, &xk}, r, j);
  ne.add<2, 3>(r, j, {i, i + 1, i + 2}, nullptr);
}

}  // namespace lanegeo::core::detail
