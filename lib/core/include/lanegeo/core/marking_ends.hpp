// Marking ends as landmarks along the road (ours, not in the paper). A continuous lane line
// tells where the road is across, never along; the end of a painted dash, of a stop line or
// of a line at a junction mouth tells both. Where the map draws those ends (a map extracted
// from aerial imagery draws every dash), a detected end matched to a map end becomes a
// point-to-point landmark (Eq. 1 as written) next to the point-to-line ones.
//
// A detection polyline also ends where the camera's view or an occlusion cuts it; those
// ends are not paint.
// - View cut: recognised from the frame itself. An end closer than `edge_margin_m` to the
//   extent of all the frame's detection points (nearest / farthest x, widest |y|) is not
//   used; a dash partly outside the view gives its inner end only. (The detector's view is
//   the box x ∈ [min, max], |y| ≤ max; a cut point lies on it, so on the frame's extent.)
// - Occlusion: it cuts one line into pieces that continue each other across a gap. End E of
//   one piece faces end F of another when F lies ahead along E's outward direction by at
//   most `continuation_max_gap_m`, within `continuation_lateral_m` of E's line, pointing
//   back (outward directions opposed by at least min_direction_cos). The gap between E and
//   F may be paint's (a dash gap, a missed dash) or an occlusion's: the frame cannot tell,
//   the map can. A facing pair is used only when both ends match free map ends and the
//   map's distance between those equals the detected gap within `gap_tolerance_m`; an end
//   facing a piece that gives no usable end (too short, untyped, cut) cannot be checked and
//   is not used. An occlusion that hides a dash end leaves the gap longer than the map's
//   by the hidden paint, so both of its cut ends fall out, wherever they are.
// What remains (an occlusion that reaches out of the view, leaving no piece beyond) is
// rare and bounded by the ends' Cauchy loss in the graph (window_graph.hpp).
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
  // Occlusion rule (header). 15 m covers the detector's occlusion gaps (2-10 m) plus the
  // paint they cut off, and the dash gaps (6 m, 12 m) of typical patterns.
  double continuation_max_gap_m = 15.0;  // farthest facing end along the line (m)
  double continuation_lateral_m = 0.3;   // its largest offset from the line (m): less than
                                         // a double line's spacing or a shifted copy's
  double gap_tolerance_m = 0.5;          // |map gap - detected gap| of a usable pair (m)
  // How far a matched end may lie from where the map draws it, each axis (m): the map's
  // digitising of ends (about 0.1 m on aerial imagery). That error is the same every time
  // the end is seen, so the published covariance holds it as one offset of the end shared
  // by every landmark matched to it in the window (GraphLandmark::map_offset_sigma_m). The
  // solve leaves it out: weighing it in cost accuracy (urban aerial seed 1: ATE 0.089 ->
  // 0.109 m; an exact map: along-track 0.1 -> 0.9 m).
  double position_sigma_m = 0.10;
};

/// MarkingEnd::facing when no end faces it.
inline constexpr std::size_t kNoFacingEnd = static_cast<std::size_t>(-1);

/// One end of a polyline: the end point and the unit direction pointing out of the line.
struct MarkingEnd {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d outward = Eigen::Vector2d::UnitX();
  MarkingType type = MarkingType::Unknown;
  std::size_t facing = kNoFacingEnd;  // index of the end across a gap on the same line
};

/// A matched pair: detected end (vehicle frame) and map end (world frame).
struct EndMatch {
  Eigen::Vector2d detection = Eigen::Vector2d::Zero();
  Eigen::Vector2d landmark = Eigen::Vector2d::Zero();
};

/// Buffers of detectedEnds / matchEnds, kept by the caller between frames: no allocation
/// once they have grown.
struct EndScratch {
  /// One end of any detection polyline (also short, untyped or cut ones: an occlusion can
  /// leave such a piece across the gap).
  struct RawEnd {
    Eigen::Vector2d position;
    Eigen::Vector2d outward;
    std::size_t polyline = 0;
    std::size_t used = kNoFacingEnd;  // index in the returned ends, or none
  };
  std::vector<RawEnd> raw;
  std::vector<MarkingEnd> ends;
  std::vector<bool> flags_a, flags_b;
  std::vector<std::size_t> new_index;
  std::vector<std::uint32_t> near, markings;
  std::vector<Eigen::Vector2d> landmarks;
};

/// Both ends of each polyline of at least min_polyline_length_m that are not view cuts,
/// with the end each faces across a gap; ends facing an unusable piece are left out (see the
/// header comment). Polylines need >= 2 distinct points (cleaned).
std::vector<MarkingEnd> detectedEnds(const std::vector<Polyline2>& polylines,
                                     const std::vector<MarkingType>& types,
                                     const MarkingEndConfig& config);
/// The same into `out` (cleared first), through `scratch`.
void detectedEnds(const std::vector<Polyline2>& polylines, const std::vector<MarkingType>& types,
                  const MarkingEndConfig& config, EndScratch& scratch, std::vector<MarkingEnd>& out);

/// For each detected end placed in the world at `pose`, the nearest free map end within
/// match_radius_m whose outward direction agrees and whose type is compatible; ends with
/// no candidate or an ambiguous one (second candidate within ambiguity_margin_m) are left
/// out, and so are facing pairs whose map gap differs from the detected one (header). At
/// most max_per_frame matches, in the order of `ends`.
std::vector<EndMatch> matchEnds(const std::vector<MarkingEnd>& ends, const Pose2& pose,
                                const LaneMap& map, const MarkingEndConfig& config);
/// The same into `out` (cleared first), through `scratch`.
void matchEnds(const std::vector<MarkingEnd>& ends, const Pose2& pose, const LaneMap& map,
               const MarkingEndConfig& config, EndScratch& scratch, std::vector<EndMatch>& out);

}  // namespace lanegeo::core
