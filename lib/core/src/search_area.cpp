#include "lanegeo/core/search_area.hpp"

#include <algorithm>
#include <cmath>

namespace lanegeo::core {

double selfTuningFactor(double s_i, double s_min) {
  if (!std::isfinite(s_i) || !std::isfinite(s_min) || s_min >= 0.0) return 0.0;
  if (s_i >= 0.0) return 0.0;
  return std::min(1.0, s_i / s_min);  // Eq. 8: Φ if S_i ≤ S_min, else Φ · S_i / S_min
}

SearchArea selfTunedSearchArea(const SearchArea& phi_max, double s_i, double s_min) {
  return phi_max.scaled(selfTuningFactor(s_i, s_min));
}

}  // namespace lanegeo::core
