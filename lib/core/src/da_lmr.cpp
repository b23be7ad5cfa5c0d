#include "lanegeo/core/da_lmr.hpp"

#include "lanegeo/core/polyline.hpp"

namespace lanegeo::core {

std::vector<DalmrPoint> dalmrPoints(const Polyline2& clean_points, std::uint32_t polyline_index,
                                    const DalmrConfig& config, std::size_t max_points,
                                    MarkingType type) {
  const Polyline2 resampled = resamplePolyline(clean_points, config.resample_step_m, max_points);
  const std::vector<double> delta = absoluteDeltaAngles(resampled);
  const std::vector<Eigen::Vector2d> tangents = polylineTangents(resampled);
  std::vector<DalmrPoint> out(resampled.size());
  for (std::size_t l = 0; l < resampled.size(); ++l) {
    out[l].position = resampled[l];
    out[l].weighted_delta_angle_m = delta[l] * config.delta_angle_weight_m_per_rad;  // Eq. 6
    out[l].tangent = tangents[l];
    out[l].polyline = polyline_index;
    out[l].type = type;
  }
  return out;
}

}  // namespace lanegeo::core
