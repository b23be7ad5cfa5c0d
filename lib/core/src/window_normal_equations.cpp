#include "window_normal_equations.hpp"

#include "window_factors.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstring>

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

/// ρ' of the landmark's loss at the squared whitened residual (1 without a loss): its weight
/// in the solve's Gauss-Newton step.
double lossWeight(LandmarkLoss& loss, double squared) {
  const ceres::LossFunction* f = loss.get();
  if (f == nullptr) return 1.0;
  double rho[3];
  f->Evaluate(squared, rho);
  return std::max(rho[1], 0.0);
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
      const Eigen::Matrix3d term = jc.template middleCols<3>(3 * p).transpose() * jc.template middleCols<3>(3 * q);
      h_.block<3, 3>(bp, bq) += term;
      if (mirror_ != nullptr) mirror_->h_.block<3, 3>(bp, bq) += term;
    }
    if (b_ != nullptr) b_->segment<3>(bp).noalias() += jc.template middleCols<3>(3 * p).transpose() * rc;
  }
}

void NormalEquations::addPosePrior(Eigen::Index block, const Eigen::Vector3d& mean,
                                   const Eigen::Matrix3d& info, const Eigen::Vector3d& x) {
  // PosePriorResidual: J = L (the wrapped yaw difference has derivative 1), so JᵀJ = LᵀL = Λ.
  const Eigen::Matrix3d sym = 0.5 * (info + info.transpose());
  h_.block<3, 3>(3 * block, 3 * block) += sym;
  if (mirror_ != nullptr) mirror_->h_.block<3, 3>(3 * block, 3 * block) += sym;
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

namespace {

/// A map feature's key: a line's map marking; an end's exact map position, mixed into 63 bits.
std::uint64_t featureKey(const GraphLandmark& lm, bool end) {
  if (!end) return static_cast<std::uint64_t>(lm.map_marking) << 1U;
  std::uint64_t bx = 0, by = 0;
  std::memcpy(&bx, &lm.landmark.x(), sizeof bx);
  std::memcpy(&by, &lm.landmark.y(), sizeof by);
  return (((bx * 0x9E3779B97F4A7C15ULL) ^ (by + 0x632BE59BD9B4E019ULL + (bx << 6U) + (bx >> 2U))) << 1U) | 1U;
}

}  // namespace

void addLineSet(NormalEquations& ne, Eigen::Index block, const Eigen::Matrix<double, 5, 5>& s,
                const Eigen::Vector2d& origin, const Eigen::Vector3d& x) {
  const double c = std::cos(x.z()), sn = std::sin(x.z());
  Eigen::Matrix<double, 5, 1> z;
  z << x.x() - origin.x(), x.y() - origin.y(), c, sn, 1.0;
  Eigen::Matrix<double, 5, 3> j;  // S ∂z/∂x: ∂z/∂x = (e₁, e₂, (0, 0, -sin θ, cos θ, 0))
  j.col(0) = s.col(0);
  j.col(1) = s.col(1);
  j.col(2) = c * s.col(3) - sn * s.col(2);
  ne.add<5, 1>(Eigen::Matrix<double, 5, 1>(s * z), j, {block}, nullptr);
}

void addLandmarks(NormalEquations& ne, Eigen::Index block, const std::vector<GraphLandmark>& landmarks,
                  const WindowGraphConfig& config, const Eigen::Vector3d& x, const LandmarkSpread* spread,
                  bool line_set_added) {
  const double c = std::cos(x.z()), s = std::sin(x.z());
  for (const GraphLandmark& lm : landmarks) {
    const bool in_set = line_set_added && inLineSet(lm, config);
    if (in_set && (spread == nullptr || !(lm.map_offset_sigma_m > 0.0))) continue;  // in H already
    LandmarkLoss loss(lm, config);
    Eigen::Matrix<double, 2, 3> de;
    const Eigen::Vector2d e = landmarkError(lm.detection, lm.landmark, x.data(), c, s, &de);  // Eq. 1
    const bool end = !config.point_to_line || lm.point_to_point;
    const bool shifts = spread != nullptr && lm.map_offset_sigma_m > 0.0;
    Eigen::Matrix<double, 3, 2> response;  // set below where `shifts`
    if (!end) {  // PointToLineResidual: r = nᵀe / σ
      const Eigen::Vector2d n = lm.normal.normalized();
      const double inv_sigma = 1.0 / lineSigma(n, lm.covariance);
      const Eigen::Matrix<double, 1, 1> r(inv_sigma * n.dot(e));
      const Eigen::Matrix<double, 1, 3> j = inv_sigma * n.transpose() * de;
      double w = 1.0;
      if (!in_set) {  // (in the set: H and M have it, addLineSet; only its map feature below)
        if (spread == nullptr) {
          ne.add<1, 1>(r, j, {block}, loss.get());
          continue;
        }
        if (loss.get() == nullptr) {  // J̃ᵀJ̃ in H and f J̃ᵀJ̃ in M: once, into `lines`
          spread->lines.add<1, 1>(r, j, {block}, nullptr);
        } else {
          ne.add<1, 1>(r, j, {block}, loss.get());
          w = lossWeight(loss, r.squaredNorm());
          spread->m.add<1, 1>(r, Eigen::Matrix<double, 1, 3>(w * spread->root_scale * j), {block}, nullptr);
        }
      }
      if (!shifts) continue;
      response << -w * inv_sigma * j.transpose(), Eigen::Vector3d::Zero();  // the marking moved by δ n: ∂r/∂δ = -1/σ
    } else {  // PointToPointResidual: r = L e with LᵀL = Σ_s⁻¹
      const Eigen::Matrix2d l = sqrtInformation(lm.covariance);
      const Eigen::Vector2d r = l * e;
      const Eigen::Matrix<double, 2, 3> j = l * de;
      ne.add<2, 1>(r, j, {block}, loss.get());
      if (spread == nullptr) continue;
      const double w = lossWeight(loss, r.squaredNorm());
      spread->m.add<2, 1>(r, Eigen::Matrix<double, 2, 3>(w * spread->root_scale * j), {block}, nullptr);
      if (!shifts) continue;
      response.noalias() = -w * j.transpose() * l;  // the end moved by δ: ∂r/∂δ = -L
    }
    spread->shifts.push_back(MapShift{featureKey(lm, end), block, lm.map_offset_sigma_m, response});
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
