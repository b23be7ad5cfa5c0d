// Pseudo-entropy of a set of detection polylines (paper Eq. 7):
//   S = - Σ_h Σ_l Δα_hl · log(Δα_hl + 1),   Δα the absolute delta angle (rad), so S ≤ 0.
//
// Step normalisation (ours, the paper leaves it open). The double sum grows with the number
// of points, i.e. with 1 / step. The polylines are resampled at `entropy_step_m` and the
// sum is divided by that step expressed in metres:
//   S = (1 m / s) · Eq. 7,  unit 1/m.
// For a smooth arc of total turn Θ over length L, Δα = Θ s / L at L / s points and
// Δα log(1 + Δα) ≈ Δα², so S ≈ -Θ² / L regardless of the step: S_min keeps its meaning
// when the step changes. The step itself is coarser than the DA-LMR step because the
// detector noise (σ ≈ 5 cm) makes Δα at 1 m spacing ≈ 0.12 rad of pure noise, which would
// swamp Eq. 7 on a straight road; at 3 m it is ≈ 0.04 rad (S ≈ -0.04 /m for 200 m of
// straight detections) while a 90° corner arc of radius 8 m still gives S ≈ -0.16 /m.
#pragma once

#include <vector>

#include "lanegeo/core/marking.hpp"

namespace lanegeo::core {

struct PseudoEntropyConfig {
  double entropy_step_m = 3.0;  // resampling step of the detections for Eq. 7 (m)
};

/// Eq. 7 on one 1-D signal of absolute delta angles (rad); no step normalisation.
double pseudoEntropyOfDeltas(const std::vector<double>& absolute_delta_angles_rad);

/// Normalised S (1/m) of clean detection polylines (vehicle frame), see the file comment.
double pseudoEntropy(const std::vector<Polyline2>& clean_polylines,
                     const PseudoEntropyConfig& config, std::size_t max_points_per_polyline);

/// Buffers of pseudoEntropy, kept by the caller between frames (no allocation once large
/// enough).
struct PseudoEntropyScratch {
  Polyline2 resampled;
  std::vector<double> delta;
};
/// The same through `scratch`.
double pseudoEntropy(const std::vector<Polyline2>& clean_polylines, const PseudoEntropyConfig& config,
                     std::size_t max_points_per_polyline, PseudoEntropyScratch& scratch);

}  // namespace lanegeo::core
