#include "lanegeo/core/pseudo_entropy.hpp"

#include <cmath>

#include "lanegeo/core/polyline.hpp"

namespace lanegeo::core {

double pseudoEntropyOfDeltas(const std::vector<double>& absolute_delta_angles_rad) {
  double s = 0.0;
  for (const double a : absolute_delta_angles_rad) s -= a * std::log(a + 1.0);  // Eq. 7
  return s;
}

double pseudoEntropy(const std::vector<Polyline2>& clean_polylines,
                     const PseudoEntropyConfig& config, std::size_t max_points_per_polyline) {
  PseudoEntropyScratch scratch;
  return pseudoEntropy(clean_polylines, config, max_points_per_polyline, scratch);
}

double pseudoEntropy(const std::vector<Polyline2>& clean_polylines, const PseudoEntropyConfig& config,
                     std::size_t max_points_per_polyline, PseudoEntropyScratch& scratch) {
  if (!(config.entropy_step_m > 0.0)) return 0.0;
  double s = 0.0;
  for (const Polyline2& line : clean_polylines) {
    resamplePolylineInto(line, config.entropy_step_m, max_points_per_polyline, scratch.resampled);
    absoluteDeltaAnglesInto(scratch.resampled, scratch.delta);
    s += pseudoEntropyOfDeltas(scratch.delta);
  }
  return s / config.entropy_step_m;  // step normalisation, see the header
}

}  // namespace lanegeo::core
