#include "lanegeo/core/marking_ends.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lanegeo/core/da_lmr.hpp"
#include "lanegeo/core/polyline.hpp"

namespace lanegeo::core {

std::vector<MarkingEnd> detectedEnds(const std::vector<Polyline2>& polylines,
                                     const std::vector<MarkingType>& types,
                                     const MarkingEndConfig& config) {
  std::vector<MarkingEnd> ends;
  if (!config.enabled) return ends;
  double min_x = std::numeric_limits<double>::infinity(), max_x = -min_x, max_abs_y = 0.0;
  for (const Polyline2& line : polylines) {
    for (const Eigen::Vector2d& p : line) {
      min_x = std::min(min_x, p.x());
      max_x = std::max(max_x, p.x());
      max_abs_y = std::max(max_abs_y, std::abs(p.y()));
    }
  }
  const double m = config.edge_margin_m;
  const auto insideView = [&](const Eigen::Vector2d& p) {
    return p.x() > min_x + m && p.x() < max_x - m && std::abs(p.y()) < max_abs_y - m;
  };
  for (std::size_t h = 0; h < polylines.size(); ++h) {
    const Polyline2& line = polylines[h];
    if (line.size() < 2 || polylineLength(line) < config.min_polyline_length_m) continue;
    const MarkingType type = h < types.size() ? types[h] : MarkingType::Unknown;
    if (config.require_known_type && type == MarkingType::Unknown) continue;
    const std::array<Eigen::Vector2d, 2> out = outwardEndDirections(line);
    if (insideView(line.front())) ends.push_back({line.front(), out[0], type});
    if (insideView(line.back())) ends.push_back({line.back(), out[1], type});
  }
  return ends;
}

std::vector<EndMatch> matchEnds(const std::vector<MarkingEnd>& ends, const Pose2& pose,
                                const LaneMap& map, const MarkingEndConfig& config) {
  std::vector<EndMatch> matches;
  if (!config.enabled || map.empty()) return matches;
  const Eigen::Matrix2d rot = pose.rotation();
  const double query_radius = config.match_radius_m + map.config().dalmr.resample_step_m;
  std::vector<std::uint32_t> near;
  std::vector<std::uint32_t> markings;
  for (const MarkingEnd& end : ends) {
    if (matches.size() >= config.max_per_frame) break;
    const Eigen::Vector2d p = pose.transform(end.position);
    const Eigen::Vector2d out = rot * end.outward;
    near.clear();
    map.radiusQuery(p, query_radius, near);
    markings.clear();
    for (const std::uint32_t i : near) markings.push_back(map.points()[i].polyline);
    std::sort(markings.begin(), markings.end());
    markings.erase(std::unique(markings.begin(), markings.end()), markings.end());
    double best = std::numeric_limits<double>::infinity(), second = best;
    Eigen::Vector2d best_end = Eigen::Vector2d::Zero();
    for (const std::uint32_t mk : markings) {
      for (const MapEnd& me : map.endsOf(mk)) {
        if (!me.free || !typesCompatible(end.type, map.markings()[mk].type)) continue;
        if (out.dot(me.outward) < config.min_direction_cos) continue;
        const double d = (me.position - p).norm();
        if (d > config.match_radius_m) continue;
        if (d < best) {
          second = best;
          best = d;
          best_end = me.position;
        } else {
          second = std::min(second, d);
        }
      }
    }
    if (std::isfinite(best) && !(second < best + config.ambiguity_margin_m)) {
      matches.push_back({end.position, best_end});
    }
  }
  return matches;
}

}  // namespace lanegeo::core
