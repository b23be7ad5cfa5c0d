// The DC-SAC search area Φ = (x_max, y_max, θ_max) around the predicted pose (vehicle frame:
// x forward, y left), and its self-tuning from the pseudo-entropy (paper Eq. 8).
#pragma once

namespace lanegeo::core {

struct SearchArea {
  double x_m = 0.0;      // max |Δx| of a correction, vehicle frame (m)
  double y_m = 0.0;      // max |Δy| of a correction, vehicle frame (m)
  double yaw_rad = 0.0;  // max |Δθ| of a correction (rad)

  bool isZero() const { return x_m <= 0.0 && y_m <= 0.0 && yaw_rad <= 0.0; }
  SearchArea scaled(double f) const { return {x_m * f, y_m * f, yaw_rad * f}; }
};

/// Eq. 8: Φ_i = Φ · min(1, S_i / S_min), S_min < 0 the saturation. S_i > 0 (impossible for
/// Eq. 7, but guarded) gives Φ_i = 0; a non-finite S_i or S_min ≥ 0 gives Φ_i = 0 (the NN
/// fallback is the safe side).
SearchArea selfTunedSearchArea(const SearchArea& phi_max, double s_i, double s_min);

/// The factor min(1, S_i / S_min) of Eq. 8, in [0, 1].
double selfTuningFactor(double s_i, double s_min);

}  // namespace lanegeo::core
