// NN radius association of DC-SAC (dc_sac.hpp): the final associations under ΔT* and the
// whole association of Φ = 0.
#include <cmath>

#include "frame2.hpp"
#include "lanegeo/core/dc_sac.hpp"

namespace lanegeo::core {

namespace {

Eigen::Vector2d perpendicular(const Eigen::Vector2d& t) { return {-t.y(), t.x()}; }

}  // namespace

std::vector<Association> associateNearest(const std::vector<DalmrPoint>& det,
                                          const LocalMap& local, const Pose2& pose,
                                          double threshold_m, double* truncated_score, double min_abs_cos) {
  std::vector<Association> out;
  associateNearest(det, local, pose, threshold_m, truncated_score, min_abs_cos, out);
  return out;
}

void associateNearest(const std::vector<DalmrPoint>& det, const LocalMap& local, const Pose2& pose,
                      double threshold_m, double* truncated_score, double min_abs_cos,
                      std::vector<Association>& out) {
  out.clear();
  out.reserve(det.size());
  const double tau2 = threshold_m * threshold_m;
  double sum = 0.0;
  const detail::Frame2 f(pose);
  for (std::size_t k = 0; k < det.size(); ++k) {
    const Eigen::Vector2d p = f.transform(det[k].position);
    double d2 = tau2;
    const Eigen::Vector2d tangent = f.r * det[k].tangent;
    const int j = local.nearest(p, det[k].weighted_delta_angle_m, det[k].type, threshold_m, &d2, &tangent,
                                min_abs_cos);
    if (j < 0 || d2 > tau2) {
      sum += tau2;
      continue;
    }
    sum += d2;
    const DalmrPoint& l = local.point(static_cast<std::size_t>(j));
    Association a;
    a.detection = static_cast<std::uint32_t>(k);
    a.map_point = local.mapIndex(static_cast<std::size_t>(j));
    // Foot point on the marking's tangent line: removes the along-line quantisation of
    // the resampling step (the map marking is continuous between its DA-LMR points).
    a.landmark = l.position + l.tangent * l.tangent.dot(p - l.position);
    a.normal = perpendicular(l.tangent);
    a.distance_m = std::sqrt(d2);
    out.push_back(a);
  }
  if (truncated_score != nullptr)
    *truncated_score = det.empty() ? 1.0 : sum / (tau2 * static_cast<double>(det.size()));
}

double associationMinAbsCos(const DcSacConfig& config) {
  constexpr double kHalfPi = 1.57079632679489661923;
  return config.association_max_angle_rad >= kHalfPi ? 0.0 : std::cos(config.association_max_angle_rad);
}

}  // namespace lanegeo::core
