#include "lanegeo/core/marking_ends.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lanegeo/core/da_lmr.hpp"
#include "lanegeo/core/polyline.hpp"

namespace lanegeo::core {

namespace {

using RawEnd = EndScratch::RawEnd;

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// The nearest end of another polyline that continues `e`'s line across a gap (header rule),
/// or kNoFacingEnd.
std::size_t facingRawEnd(const std::vector<RawEnd>& raw, std::size_t e, const MarkingEndConfig& c) {
  std::size_t best = kNoFacingEnd;
  double best_gap = c.continuation_max_gap_m;
  for (std::size_t k = 0; k < raw.size(); ++k) {
    if (raw[k].polyline == raw[e].polyline) continue;
    const Eigen::Vector2d d = raw[k].position - raw[e].position;
    const double gap = d.dot(raw[e].outward);
    if (!(gap > 0.0) || gap > best_gap) continue;
    if (std::abs(cross(raw[e].outward, d)) > c.continuation_lateral_m) continue;
    if (-raw[k].outward.dot(raw[e].outward) < c.min_direction_cos) continue;
    best = k;
    best_gap = gap;
  }
  return best;
}

}  // namespace

std::vector<MarkingEnd> detectedEnds(const std::vector<Polyline2>& polylines,
                                     const std::vector<MarkingType>& types,
                                     const MarkingEndConfig& config) {
  EndScratch scratch;
  std::vector<MarkingEnd> out;
  detectedEnds(polylines, types, config, scratch, out);
  return out;
}

void detectedEnds(const std::vector<Polyline2>& polylines, const std::vector<MarkingType>& types,
                  const MarkingEndConfig& config, EndScratch& scratch, std::vector<MarkingEnd>& kept) {
  kept.clear();
  std::vector<MarkingEnd>& ends = scratch.ends;
  ends.clear();
  if (!config.enabled) return;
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
  // 1 the ends of every polyline; those of long enough, typed lines inside the view are used
  std::vector<RawEnd>& raw = scratch.raw;
  raw.clear();
  for (std::size_t h = 0; h < polylines.size(); ++h) {
    const Polyline2& line = polylines[h];
    if (line.size() < 2) continue;
    const std::array<Eigen::Vector2d, 2> out = outwardEndDirections(line);
    const MarkingType type = h < types.size() ? types[h] : MarkingType::Unknown;
    const bool usable = polylineLength(line) >= config.min_polyline_length_m &&
                        !(config.require_known_type && type == MarkingType::Unknown);
    for (int side = 0; side < 2; ++side) {
      const Eigen::Vector2d& p = side == 0 ? line.front() : line.back();
      RawEnd r{p, out[static_cast<std::size_t>(side)], h, kNoFacingEnd};
      if (usable && insideView(p)) {
        r.used = ends.size();
        ends.push_back({p, r.outward, type, kNoFacingEnd});
      }
      raw.push_back(r);
    }
  }
  // 2 an end facing a continuation of its line is kept only with a used partner (to be
  //   checked against the map's gap by matchEnds); facing an unusable piece: dropped
  std::vector<bool>& keep = scratch.flags_a;
  keep.assign(ends.size(), true);
  for (std::size_t e = 0; e < raw.size(); ++e) {
    if (raw[e].used == kNoFacingEnd) continue;
    const std::size_t f = facingRawEnd(raw, e, config);
    if (f == kNoFacingEnd) continue;
    if (raw[f].used == kNoFacingEnd) keep[raw[e].used] = false;
    else ends[raw[e].used].facing = raw[f].used;
  }
  // 3 compact, renumbering the partners
  std::vector<std::size_t>& new_index = scratch.new_index;
  new_index.assign(ends.size(), kNoFacingEnd);
  for (std::size_t e = 0; e < ends.size(); ++e) {
    if (!keep[e]) continue;
    new_index[e] = kept.size();
    kept.push_back(ends[e]);
  }
  for (MarkingEnd& e : kept)
    if (e.facing != kNoFacingEnd) e.facing = new_index[e.facing];
}

std::vector<EndMatch> matchEnds(const std::vector<MarkingEnd>& ends, const Pose2& pose,
                                const LaneMap& map, const MarkingEndConfig& config) {
  EndScratch scratch;
  std::vector<EndMatch> out;
  matchEnds(ends, pose, map, config, scratch, out);
  return out;
}

void matchEnds(const std::vector<MarkingEnd>& ends, const Pose2& pose, const LaneMap& map,
               const MarkingEndConfig& config, EndScratch& scratch, std::vector<EndMatch>& matches) {
  matches.clear();
  if (!config.enabled || map.empty()) return;
  const Eigen::Matrix2d rot = pose.rotation();
  const double query_radius = config.match_radius_m + map.config().dalmr.resample_step_m;
  std::vector<std::uint32_t>& near = scratch.near;
  std::vector<std::uint32_t>& markings = scratch.markings;
  // 1 every end's nearest unambiguous free map end
  std::vector<bool>& found = scratch.flags_a;
  found.assign(ends.size(), false);
  std::vector<Eigen::Vector2d>& landmark = scratch.landmarks;
  landmark.assign(ends.size(), Eigen::Vector2d::Zero());
  for (std::size_t e = 0; e < ends.size(); ++e) {
    const MarkingEnd& end = ends[e];
    const Eigen::Vector2d p = pose.transform(end.position);
    const Eigen::Vector2d out = rot * end.outward;
    near.clear();
    map.radiusQuery(p, query_radius, near);
    markings.clear();
    for (const std::uint32_t i : near) markings.push_back(map.points()[i].polyline);
    std::sort(markings.begin(), markings.end());
    markings.erase(std::unique(markings.begin(), markings.end()), markings.end());
    double best = std::numeric_limits<double>::infinity(), second = best;
    for (const std::uint32_t mk : markings) {
      for (const MapEnd& me : map.endsOf(mk)) {
        if (!me.free || !typesCompatible(end.type, map.markings()[mk].type)) continue;
        if (out.dot(me.outward) < config.min_direction_cos) continue;
        const double d = (me.position - p).norm();
        if (d > config.match_radius_m) continue;
        if (d < best) {
          second = best;
          best = d;
          landmark[e] = me.position;
        } else {
          second = std::min(second, d);
        }
      }
    }
    found[e] = std::isfinite(best) && !(second < best + config.ambiguity_margin_m);
  }
  // 2 facing ends (an occlusion or a real gap between two pieces of one line): both matched
  //   and the map's gap as long as the detected one, else neither is used
  std::vector<bool>& use = scratch.flags_b;
  use = found;
  for (std::size_t e = 0; e < ends.size(); ++e) {
    const std::size_t f = ends[e].facing;
    if (f == kNoFacingEnd || f >= ends.size()) continue;
    const double detected_gap = (ends[f].position - ends[e].position).norm();
    use[e] = found[e] && found[f] &&
             std::abs((landmark[f] - landmark[e]).norm() - detected_gap) <= config.gap_tolerance_m;
  }
  // 3 in the order of `ends`, at most max_per_frame
  for (std::size_t e = 0; e < ends.size() && matches.size() < config.max_per_frame; ++e)
    if (use[e]) matches.push_back({ends[e].position, landmark[e]});
}

}  // namespace lanegeo::core
