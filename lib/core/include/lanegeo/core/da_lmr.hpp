// DA-LMR, the delta-angle lane-marking representation (paper Eq. 6): every polyline is
// resampled at a fixed step and each point becomes p = (x, y, Δα·w). Lanegeo uses the
// absolute Δα so that the representation does not depend on the direction in which a
// marking was drawn (maps and detectors disagree about it).
#pragma once

#include <cstdint>
#include <vector>

#include "lanegeo/core/marking.hpp"

namespace lanegeo::core {

struct DalmrConfig {
  // Resampling step of map and detections (m). 1 m: the detector's own point spacing, so
  // no detection information is thrown away; map precision does not depend on it because
  // landmarks are refined to the foot point on the map segment (see Association).
  double resample_step_m = 1.0;
  // w of Eq. 6 (m per rad): third coordinate = |Δα| * w. 0.5 m/rad keeps the detector's
  // Δα noise at 1 m spacing (≈0.12 rad for 5 cm point noise) at ≈6 cm, well inside the
  // inlier threshold, while a sharp 90° corner stands ≈0.8 m out of the plane.
  double delta_angle_weight_m_per_rad = 0.5;
};

/// One DA-LMR point (Eq. 6) plus what the association needs about its marking.
struct DalmrPoint {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // m (frame of its polyline)
  double weighted_delta_angle_m = 0.0;                 // |Δα| * w, m
  Eigen::Vector2d tangent = Eigen::Vector2d::UnitX();  // unit, along the polyline
  std::uint32_t polyline = 0;                          // index of its polyline
  MarkingType type = MarkingType::Unknown;             // solid / dashed / unknown
};

/// Types are compatible unless both are known and differ (a detector that cannot tell
/// reports Unknown). A dashed detection never matches a solid map line: on a road whose
/// lanes are all 3.5 m wide this is what tells the lanes apart.
inline bool typesCompatible(MarkingType a, MarkingType b) {
  return a == MarkingType::Unknown || b == MarkingType::Unknown || a == b;
}

/// Resamples a clean polyline (see cleanPolyline) and builds its DA-LMR points.
std::vector<DalmrPoint> dalmrPoints(const Polyline2& clean_points, std::uint32_t polyline_index,
                                    const DalmrConfig& config, std::size_t max_points,
                                    MarkingType type = MarkingType::Unknown);

/// Buffers of appendDalmrPoints, kept by the caller between frames.
struct DalmrScratch {
  Polyline2 resampled;
  std::vector<double> delta;
};

/// dalmrPoints appended to `out`, through `scratch`: no allocation once the buffers are
/// large enough.
void appendDalmrPoints(const Polyline2& clean_points, std::uint32_t polyline_index, const DalmrConfig& config,
                       std::size_t max_points, MarkingType type, DalmrScratch& scratch,
                       std::vector<DalmrPoint>& out);

/// Squared distance between two DA-LMR points in the 3-D space of Eq. 6 (m²).
inline double dalmrDistanceSquared(const Eigen::Vector2d& a, double a_w, const Eigen::Vector2d& b,
                                   double b_w) {
  const double dw = a_w - b_w;
  return (a - b).squaredNorm() + dw * dw;
}

}  // namespace lanegeo::core
