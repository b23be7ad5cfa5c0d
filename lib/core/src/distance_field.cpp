#include "lanegeo/core/distance_field.hpp"

#include <algorithm>
#include <cmath>

namespace lanegeo::core {

void DistanceField::build(const LaneMap& map, const Eigen::Vector2d& centre, double radius_m,
                          double cell_m, double tau_m) {
  const double cell = cell_m > 0.0 ? cell_m : 0.25;
  inv_cell_ = 1.0 / cell;
  n_ = static_cast<std::size_t>(std::ceil(2.0 * radius_m * inv_cell_)) + 1;
  origin_ = centre - Eigen::Vector2d::Constant(radius_m);
  tau2_ = static_cast<float>(tau_m * tau_m);
  for (std::vector<float>& f : fields_) f.assign(n_ * n_, tau2_);
  const double half_step = 0.5 * map.config().dalmr.resample_step_m;
  query_.clear();
  map.radiusQuery(centre, radius_m * std::sqrt(2.0) + half_step + tau_m, query_);
  map_points_ = query_.size();
  const double reach = tau_m + half_step;
  const long span = static_cast<long>(std::ceil(reach * inv_cell_));
  const long last = static_cast<long>(n_) - 1;
  for (const std::uint32_t i : query_) {
    const DalmrPoint& q = map.points()[i];
    const long cx = static_cast<long>(std::floor((q.position.x() - origin_.x()) * inv_cell_));
    const long cy = static_cast<long>(std::floor((q.position.y() - origin_.y()) * inv_cell_));
    if (cx + span < 0 || cy + span < 0 || cx - span > last || cy - span > last) continue;
    // Which fields this map point belongs to (typesCompatible from the detection's side).
    const bool to_solid = q.type != MarkingType::Dashed;
    const bool to_dashed = q.type != MarkingType::Solid;
    for (long y = std::max(0L, cy - span); y <= std::min(last, cy + span); ++y) {
      for (long x = std::max(0L, cx - span); x <= std::min(last, cx + span); ++x) {
        // Distance from the cell centre to the piece of marking q stands for.
        const Eigen::Vector2d c = origin_ + Eigen::Vector2d((static_cast<double>(x) + 0.5) * cell,
                                                            (static_cast<double>(y) + 0.5) * cell);
        const Eigen::Vector2d v = c - q.position;
        const double along = q.tangent.dot(v);
        const double perp = q.tangent.x() * v.y() - q.tangent.y() * v.x();
        const double beyond = std::max(0.0, std::abs(along) - half_step);
        const auto d2 = static_cast<float>(perp * perp + beyond * beyond);
        if (d2 >= tau2_) continue;
        const std::size_t k = static_cast<std::size_t>(y) * n_ + static_cast<std::size_t>(x);
        fields_[0][k] = std::min(fields_[0][k], d2);
        if (to_solid) fields_[1][k] = std::min(fields_[1][k], d2);
        if (to_dashed) fields_[2][k] = std::min(fields_[2][k], d2);
      }
    }
  }
}

}  // namespace lanegeo::core
