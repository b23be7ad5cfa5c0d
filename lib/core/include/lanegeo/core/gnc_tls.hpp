// Graduated non-convexity with a truncated least squares cost (Yang et al., "Graduated
// Non-Convexity for Robust Spatial Perception", RA-L 2020): the weight update of the
// Black-Rangarajan duality and the schedule of the control parameter μ.
#pragma once

#include <algorithm>
#include <cmath>

namespace lanegeo::core {

/// Initial μ: c̄² / (2 r²_max - c̄²) (makes the surrogate convex); +inf when every residual
/// is already below c̄ (nothing to graduate: all weights are 1).
inline double gncInitialMu(double max_residual_sq, double c_bar_sq) {
  const double denom = 2.0 * max_residual_sq - c_bar_sq;
  return denom > 0.0 ? c_bar_sq / denom : INFINITY;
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
