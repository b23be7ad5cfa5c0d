// Graduated non-convexity with a truncated least squares cost (Yang et al., "Graduated
// Non-Convexity for Robust Spatial Perception", RA-L 2020): the weight update of the
// Black-Rangarajan duality and the schedule of the control parameter μ: μ₀ makes the
// surrogate convex, μ grows by a constant factor, and the schedule ends at a final μ where
// the surrogate is TLS up to a band of relative width 1/μ around c̄², followed by the TLS
// weights themselves (μ = ∞).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace lanegeo::core {

/// Initial μ: c̄² / (2 r²_max - c̄²) (makes the surrogate convex); +inf when every residual
/// is already below c̄ (nothing to graduate: all weights are 1).
inline double gncInitialMu(double max_residual_sq, double c_bar_sq) {
  const double denom = 2.0 * max_residual_sq - c_bar_sq;
  return denom > 0.0 ? c_bar_sq / denom : INFINITY;
}

/// Hard bound on the schedule's length: 200 stages of ×1.4 span 29 decades of μ, more than
/// any finite residual needs (μ₀ ≥ c̄² / (2 r²_max)).
constexpr std::size_t kGncMaxStages = 200;

/// Number of finite-μ stages μ₀, μ₀·f, μ₀·f², ... before μ reaches `final_mu`:
/// ⌈log(final_mu / μ₀) / log f⌉ (0 when μ₀ ≥ final_mu or μ₀ is not finite), at most
/// kGncMaxStages. `factor` > 1.
inline std::size_t gncScheduleStages(double mu0, double final_mu, double factor) {
  if (!std::isfinite(mu0) || !(mu0 > 0.0) || !(mu0 < final_mu) || !(factor > 1.0)) return 0;
  const double n = std::ceil(std::log(final_mu / mu0) / std::log(factor));
  return n >= static_cast<double>(kGncMaxStages) ? kGncMaxStages : static_cast<std::size_t>(n);
}

/// TLS weight for squared (whitened) residual r² at control μ and threshold c̄²:
///   1 if r² ≤ μ/(μ+1) c̄²;  0 if r² ≥ (μ+1)/μ c̄²;  c̄ √(μ(μ+1)) / r - μ in between.
inline double gncTlsWeight(double r_sq, double c_bar_sq, double mu) {
  if (!std::isfinite(mu)) return r_sq <= c_bar_sq ? 1.0 : 0.0;
  if (r_sq <= mu / (mu + 1.0) * c_bar_sq) return 1.0;
  if (r_sq >= (mu + 1.0) / mu * c_bar_sq) return 0.0;
  const double w = std::sqrt(c_bar_sq * mu * (mu + 1.0) / r_sq) - mu;
  return std::clamp(w, 0.0, 1.0);
}

}  // namespace lanegeo::core
