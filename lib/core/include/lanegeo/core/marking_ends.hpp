// Marking ends as landmarks along the road (ours, not in the paper). A continuous lane line
// tells where the road is across, never along; the end of a painted dash, of a stop line or
// of a line at a junction mouth tells both. Where the map draws those ends (a map extracted
// from aerial imagery draws every dash), a detected end matched to a map end becomes a
// point-to-point landmark (Eq. 1 as written) next to the point-to-line ones.
//
// A detection polyline also ends where the camera's view or an occlusion cuts it; those
// ends are not paint. The view cut is recognised from the frame itself: an end closer than
// `edge_margin_m` to the extent of all the frame's detection points (nearest / farthest x,
// widest |y|) is not used. An occlusion end that happens to fall near a map end of the same
// direction remains possible; the graph's robust loss handles those few.
#pragma once

#include <cstddef>
#include <vector>

#include "lanegeo/core/lane_map.hpp"
#include "lanegeo/core/marking.hpp"
#include "lanegeo/core/se2.hpp"

namespace lanegeo::core {

struct MarkingEndConfig {
  bool enabled = true;
  double match_radius_m = 2.0;         // detected end to map end, at the DC-SAC pose (m)
  double ambiguity_margin_m = 0.5;     // a second candidate this much farther: ambiguous (m)
  double edge_margin_m = 1.0;          // ends this close to the frame's extent are view cuts (m)
  double min_polyline_length_m = 1.0;  // shorter detection polylines give no ends (m)
  double min_direction_cos = 0.8;      // cos of the largest angle between outward directions
  std::size_t max_per_frame = 32;      // end landmarks per frame, at most
  bool require_known_type = true;      // detections of Unknown type give no ends (false
                                       // positives are typically untyped)
};

/// One end of a polyline: the end point and the unit direction pointing out of the line.
struct MarkingEnd {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d outward = Eigen::Vector2d::UnitX();
  MarkingType type = MarkingType::Unknown;
};

/// A matched pair: detected end (vehicle frame) and map end (world frame).
struct EndMatch {
  Eigen::Vector2d detection = Eigen::Vector2d::Zero();
  Eigen::Vector2d landmark = Eigen::Vector2d::Zero();
};

/// Both ends of each polyline of at least min_polyline_length_m that are not view cuts
/// (see the header comment). Polylines need >= 2 distinct points (cleaned).
std::vector<MarkingEnd> detectedEnds(const std::vector<Polyline2>& polylines,
                                     const std::vector<MarkingType>& types,
                                     const MarkingEndConfig& config);

/// For each detected end placed in the world at `pose`, the nearest free map end within
/// match_radius_m whose outward direction agrees and whose type is compatible; ends with
/// no candidate or an ambiguous one (second candidate within ambiguity_margin_m) are left
/// out. At most max_per_frame matches, in the order of `ends`.
std::vector<EndMatch> matchEnds(const std::vector<MarkingEnd>& ends, const Pose2& pose,
                                const LaneMap& map, const MarkingEndConfig& config);

}  // namespace lanegeo::core
