// WindowGraph's own solver (graph.solver dense_lm, window_graph.hpp): Levenberg-Marquardt on
// the window's dense normal equations. The window has 3N unknowns (N = window_frames, 10 by
// default) and every factor touches at most three consecutive poses, so H = J̃ᵀJ̃ is a small
// banded matrix: accumulating it factor by factor (window_normal_equations.hpp, the robust
// losses applied as Ceres applies them) and factorising it densely costs microseconds, and
// its buffers are kept between solves, so a solve allocates nothing once the window is full
// (Ceres builds a Problem, a Program, an evaluator and a sparse factorisation every solve).
//
// The minimiser is Ceres' Levenberg-Marquardt strategy with its default settings, so that both
// solvers stop at the same minimum of the same cost (Eqs. 1-3):
//   step      (H + D/μ) δ = -g, D = diag(H) clamped to [1e-6, 1e32], g = J̃ᵀr̃;
//   quality   ϱ = (F(x) - F(x + δ)) / (-(gᵀδ + ½ δᵀHδ)), F = ½ Σ ρ(‖r̃‖²);
//   accepted  when ϱ > 1e-3: μ ← μ / max(1/3, 1 - (2ϱ - 1)³), ν ← 2;
//   rejected  otherwise: μ ← μ / ν, ν ← 2ν;
//   stops     after max_iterations steps, when |ΔF| / F ≤ 1e-6, max |g| ≤ 1e-10,
//             ‖δ‖ ≤ 1e-8 (‖x‖ + 1e-8), or μ < 1e-32; μ₀ = 1e4.
// Ceres also scales the Jacobian's columns (Jacobi scaling), which changes the path of the
// first steps slightly, not the minimum. Measured against Ceres: README, issue 13.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "lanegeo/core/window_graph.hpp"
#include "step_clock.hpp"
#include "window_factors.hpp"
#include "window_normal_equations.hpp"

namespace lanegeo::core {

namespace {

constexpr double kInitialRadius = 1e4;        // μ₀ (Ceres' initial_trust_region_radius)
constexpr double kMaxRadius = 1e16;           // Ceres' max_trust_region_radius
constexpr double kMinRadius = 1e-32;          // Ceres' min_trust_region_radius
constexpr double kMinRelativeDecrease = 1e-3;  // ϱ of an accepted step
constexpr double kFunctionTolerance = 1e-6;   // |ΔF| / F
constexpr double kGradientTolerance = 1e-10;  // max |g|
constexpr double kParameterTolerance = 1e-8;  // ‖δ‖ / (‖x‖ + tol)
constexpr double kMinDiagonal = 1e-6;         // D's clamp (Ceres' min/max_lm_diagonal)
constexpr double kMaxDiagonal = 1e32;

}  // namespace

double WindowGraph::solveOnce(int* iterations, bool* usable) {
  return config_.solver == WindowSolver::Ceres ? solveCeres(iterations, usable) : solveDense(iterations, usable);
}

void WindowGraph::accumulateWindow(detail::NormalEquations& ne, const detail::LandmarkSpread* spread) const {
  // With a spread, every factor whose noise M counts as the solve models it goes into M as
  // into H (mirrored); the landmarks and the non-holonomic prior add their own terms to M.
  detail::NormalEquations* const m = spread != nullptr ? &spread->m : nullptr;
  ne.mirror(m);
  const auto n = static_cast<Eigen::Index>(frames_.size());
  ne.addPosePrior(0, prior_mean_, prior_info_, frames_[0].x);
  const Eigen::Matrix3d abs_info = detail::absolutePriorInfo(config_);
  for (Eigen::Index k = 0; k < n; ++k) {
    const Frame& f = frames_[static_cast<std::size_t>(k)];
    ne.addPosePrior(k, toVector(f.odometry), abs_info, f.x);
    ne.mirror(nullptr);
    if (f.lines.valid) detail::addLineSet(m != nullptr ? spread->lines : ne, k, f.lines.s, f.lines.origin, f.x);
    detail::addLandmarks(ne, k, f.landmarks, config_, f.x, spread, f.lines.valid);
    ne.mirror(m);
    if (k + 1 >= n) continue;
    const Frame& g = frames_[static_cast<std::size_t>(k + 1)];
    detail::addOdometry(ne, k, detail::odometryFactor(f.odometry, g.odometry, config_), f.x, g.x);
    ne.mirror(nullptr);
    if (const auto nh = detail::nonholonomicFactor(f.stamp, g.stamp, config_))
      detail::addNonholonomic(ne, k, *nh, f.x, g.x);
    if (m != nullptr)
      if (const auto nh = detail::nonholonomicFactor(f.stamp, g.stamp, config_, true))
        detail::addNonholonomic(*m, k, *nh, f.x, g.x);
    ne.mirror(m);
    if (k + 2 >= n) continue;
    const Frame& h = frames_[static_cast<std::size_t>(k + 2)];
    if (const auto mp = detail::motionFactor(f.stamp, g.stamp, h.stamp, config_))
      detail::addMotionPrior(ne, k, *mp, f.x, g.x, h.x);
  }
  ne.mirror(nullptr);
}

double WindowGraph::solveDense(int* iterations, bool* usable) {
  const auto n = static_cast<Eigen::Index>(frames_.size());
  DenseScratch& d = dense_;
  const auto t0 = detail::StepClock::now();
  double cost = 0.0;
  {
    detail::NormalEquations ne(n, d.h, &d.b, &cost);
    accumulateWindow(ne);
  }
  *iterations += 1;  // iteration 0, the evaluation at the start (as Ceres counts)
  double mu = kInitialRadius;
  double nu = 2.0;
  const int max_steps = std::max(1, config_.max_iterations);
  for (int step = 0; step < max_steps && std::isfinite(cost); ++step) {  // bounded
    if (d.b.lpNorm<Eigen::Infinity>() <= kGradientTolerance || mu < kMinRadius) break;
    if (config_.max_solver_time_s > 0.0 && detail::msSince(t0) > 1e3 * config_.max_solver_time_s) break;
    ++*iterations;
    d.damped = d.h;
    d.damped.diagonal() += d.h.diagonal().cwiseMax(kMinDiagonal).cwiseMin(kMaxDiagonal) / mu;
    d.llt.compute(d.damped);
    if (d.llt.info() != Eigen::Success) {
      mu /= nu;
      nu *= 2.0;
      continue;
    }
    d.delta = -d.b;
    d.llt.solveInPlace(d.delta);
    d.hd.noalias() = d.h * d.delta;
    const double model_decrease = -(d.b.dot(d.delta) + 0.5 * d.delta.dot(d.hd));
    double x_norm_sq = 0.0;
    for (const Frame& f : frames_) x_norm_sq += f.x.squaredNorm();
    if (!d.delta.allFinite()) break;
    if (d.delta.norm() <= kParameterTolerance * (std::sqrt(x_norm_sq) + kParameterTolerance)) break;
    d.x_saved.resize(3 * n);
    for (Eigen::Index k = 0; k < n; ++k) {
      Frame& f = frames_[static_cast<std::size_t>(k)];
      d.x_saved.segment<3>(3 * k) = f.x;
      f.x += d.delta.segment<3>(3 * k);
    }
    double trial_cost = 0.0;
    {
      detail::NormalEquations ne(n, d.h_trial, &d.b_trial, &trial_cost);
      accumulateWindow(ne);
    }
    const double quality = model_decrease > 0.0 ? (cost - trial_cost) / model_decrease : -1.0;
    if (std::isfinite(trial_cost) && quality > kMinRelativeDecrease) {
      const double relative = std::abs(cost - trial_cost) / std::max(cost, 1e-300);
      d.h.swap(d.h_trial);  // the trial's H, g are the next step's (swaps storage, no copy)
      d.b.swap(d.b_trial);
      cost = trial_cost;
      const double r = 2.0 * quality - 1.0;
      mu = std::min(kMaxRadius, mu / std::max(1.0 / 3.0, 1.0 - r * r * r));
      nu = 2.0;
      if (relative <= kFunctionTolerance) break;
    } else {  // back to where the step started, a smaller trust region
      for (Eigen::Index k = 0; k < n; ++k) frames_[static_cast<std::size_t>(k)].x = d.x_saved.segment<3>(3 * k);
      mu /= nu;
      nu *= 2.0;
    }
  }
  bool finite = std::isfinite(cost);
  for (const Frame& f : frames_) finite = finite && f.x.allFinite();
  *usable = finite;
  return cost;
}

}  // namespace lanegeo::core
