// ATE / RPE of a run over a simulated drive, computed the way lib/eval defines them
// (dataset-format.md): ATE = RMSE of the 2-D position error without alignment; RPE = mean
// ‖t(E)‖ of E = (G_e⁻¹ G_e+1)⁻¹ (P_e⁻¹ P_e+1) over consecutive frames. Kept here so the core
// benchmark and tuning tool depend on lanegeo_core and lanegeo_sim only.
#pragma once

#include <cmath>
#include <vector>

#include "lanegeo/core/se2.hpp"

namespace lanegeo::bench {

struct DriveMetrics {
  double ate_m = 0.0;
  double rpe_m = 0.0;
  double max_error_m = 0.0;
};

inline DriveMetrics driveMetrics(const std::vector<core::Pose2>& est,
                                 const std::vector<core::Pose2>& gt) {
  DriveMetrics m;
  const std::size_t n = std::min(est.size(), gt.size());
  if (n == 0) return m;
  double sq = 0.0, rpe = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double e = (est[i].translation() - gt[i].translation()).norm();
    sq += e * e;
    m.max_error_m = std::max(m.max_error_m, e);
    if (i + 1 < n) {
      const core::Pose2 err = gt[i].between(gt[i + 1]).inverse().compose(est[i].between(est[i + 1]));
      rpe += err.translation().norm();
    }
  }
  m.ate_m = std::sqrt(sq / static_cast<double>(n));
  m.rpe_m = n > 1 ? rpe / static_cast<double>(n - 1) : 0.0;
  return m;
}

}  // namespace lanegeo::bench
