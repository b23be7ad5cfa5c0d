// A truncated distance field of the lane-marking map around a point: for every cell of a
// square grid, the squared planar distance to the nearest map marking (each DA-LMR point
// standing for its piece of marking: its tangent line, ± half a resampling step along it,
// exactly as LocalMap::nearest measures it), truncated at τ. One field per detection type
// class, so that typesCompatible holds: a Solid detection sees Solid and Unknown map
// markings, a Dashed one Dashed and Unknown, an Unknown one all.
//
// Built by splatting each map point onto the cells within τ of its piece (O(points · (τ/
// cell)²)), then looked up in O(1): the exhaustive scans of re-acquisition score thousands
// of hypotheses, too many for per-point neighbour searches. The DA-LMR Δα term of Eq. 6 is
// left out: a coarse scan only needs where the lines are.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include "lanegeo/core/lane_map.hpp"

namespace lanegeo::core {

class DistanceField {
 public:
  /// Covers the square of half-width `radius_m` around `centre` (world) with cells of
  /// `cell_m`; distances are truncated at `tau_m`. Reuses its buffers.
  void build(const LaneMap& map, const Eigen::Vector2d& centre, double radius_m, double cell_m,
             double tau_m);
  /// Squared distance (m²) from world point p to the nearest compatible marking, truncated
  /// at cap2 (m², at most τ²: one field built with the largest τ serves every smaller one);
  /// cap2 outside the grid or when nothing is within √cap2.
  float distanceSquared(const Eigen::Vector2d& p, MarkingType detection_type, float cap2) const {
    const double fx = (p.x() - origin_.x()) * inv_cell_;
    const double fy = (p.y() - origin_.y()) * inv_cell_;
    if (!(fx >= 0.0 && fy >= 0.0 && fx < static_cast<double>(n_) && fy < static_cast<double>(n_)))
      return cap2;
    const std::size_t c = static_cast<std::size_t>(fy) * n_ + static_cast<std::size_t>(fx);
    return std::min(fields_[classOf(detection_type)][c], cap2);
  }
  float tauSquared() const { return tau2_; }
  std::size_t mapPoints() const { return map_points_; }

 private:
  static std::size_t classOf(MarkingType t) {
    return t == MarkingType::Solid ? 1U : t == MarkingType::Dashed ? 2U : 0U;
  }
  std::array<std::vector<float>, 3> fields_;  // any, solid-compatible, dashed-compatible
  std::vector<std::uint32_t> query_;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  double inv_cell_ = 1.0;
  std::size_t n_ = 0;
  float tau2_ = 0.25F;
  std::size_t map_points_ = 0;
};

}  // namespace lanegeo::core
