#include "lanegeo/core/da_lmr.hpp"

#include <algorithm>

#include "lanegeo/core/polyline.hpp"

namespace lanegeo::core {

std::vector<DalmrPoint> dalmrPoints(const Polyline2& clean_points, std::uint32_t polyline_index,
                                    const DalmrConfig& config, std::size_t max_points,
                                    MarkingType type) {
  DalmrScratch scratch;
  std::vector<DalmrPoint> out;
  appendDalmrPoints(clean_points, polyline_index, config, max_points, type, scratch, out);
  return out;
}

void appendDalmrPoints(const Polyline2& clean_points, std::uint32_t polyline_index, const DalmrConfig& config,
                       std::size_t max_points, MarkingType type, DalmrScratch& scratch,
                       std::vector<DalmrPoint>& out) {
  const Polyline2& r = scratch.resampled;
  resamplePolylineInto(clean_points, config.resample_step_m, max_points, scratch.resampled);
  absoluteDeltaAnglesInto(r, scratch.delta);
  const std::size_t n = r.size();
  for (std::size_t l = 0; l < n; ++l) {
    DalmrPoint p;
    p.position = r[l];
    p.weighted_delta_angle_m = scratch.delta[l] * config.delta_angle_weight_m_per_rad;  // Eq. 6
    // The tangent of polylineTangents: along p[l+1] - p[l-1], one-sided at the ends.
    const Eigen::Vector2d d = r[std::min(l + 1, n - 1)] - r[l == 0 ? 0 : l - 1];
    const double norm = d.norm();
    if (norm > 0.0) p.tangent = d / norm;
    p.polyline = polyline_index;
    p.type = type;
    out.push_back(p);
  }
}

}  // namespace lanegeo::core
