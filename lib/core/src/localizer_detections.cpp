// Step 2 of Localizer::process (localizer.hpp): the frame in flight and its detections,
// cleaned and turned into DA-LMR points (Eq. 6) in buffers kept between frames.
#include <algorithm>
#include <string>
#include <utility>

#include "lanegeo/core/da_lmr.hpp"
#include "lanegeo/core/localizer.hpp"
#include "lanegeo/core/polyline.hpp"

namespace lanegeo::core {

Localizer::Step& Localizer::beginStep() {
  Scratch& sc = scratch_;
  Step& s = sc.step;
  for (Polyline2& p : s.det.clean_polylines) sc.polyline_pool.push_back(std::move(p));  // buffers back
  s.det.clean_polylines.clear();
  s.det.points.clear();
  s.det.types.clear();
  s.det.max_range_m = 0.0;
  s.stamp = 0.0;
  s.predicted = Pose2{};
  s.informative = false;
  s.at_bound = false;
  s.solve_failed = false;
  s.initial = Pose2{};
  s.landmarks.clear();
  return s;
}

void Localizer::prepareDetections(const Frame& f, Estimate& e, Detections& d) {
  const InputConfig& in = config_.input;
  const DalmrConfig dalmr = map_ ? map_->config().dalmr : config_.map.dalmr;
  Scratch& sc = scratch_;
  const double range2 = in.max_detection_range_m * in.max_detection_range_m;
  for (std::size_t h = 0; h < f.markings.size(); ++h) {
    if (h >= in.max_polylines_per_frame || d.points.size() >= in.max_points_per_frame) {
      e.counts.dropped_polylines += f.markings.size() - h;
      e.warnings.push_back("detection cap hit: " + std::to_string(f.markings.size() - h) +
                           " polylines ignored (input.max_polylines_per_frame / max_points_per_frame)");
      break;
    }
    sc.in_range.clear();
    for (const Eigen::Vector2d& p : f.markings[h].points) {
      if (p.allFinite() && p.squaredNorm() <= range2) sc.in_range.push_back(p);
      else ++e.counts.dropped_points;
    }
    if (sc.polyline_pool.empty()) sc.polyline_pool.emplace_back();
    Polyline2& clean = sc.polyline_pool.back();  // a buffer of an earlier frame
    e.counts.dropped_points += cleanPolylineInto(sc.in_range, in.min_segment_m, clean).dropped_duplicates;
    if (clean.size() < 2) {
      ++e.counts.dropped_polylines;
      continue;
    }
    const std::size_t room = std::min(in.max_points_per_polyline, in.max_points_per_frame - d.points.size());
    const MarkingType type = in.use_marking_type ? f.markings[h].type : MarkingType::Unknown;
    const std::size_t first = d.points.size();
    appendDalmrPoints(clean, static_cast<std::uint32_t>(d.clean_polylines.size()), dalmr, room, type, sc.dalmr,
                      d.points);
    for (std::size_t k = first; k < d.points.size(); ++k)
      d.max_range_m = std::max(d.max_range_m, d.points[k].position.norm());
    d.clean_polylines.push_back(std::move(clean));
    sc.polyline_pool.pop_back();
    d.types.push_back(type);
  }
  if (e.counts.dropped_points > 0)
    e.warnings.push_back(std::to_string(e.counts.dropped_points) +
                         " detection points dropped (non-finite, duplicate or out of range)");
}

}  // namespace lanegeo::core
