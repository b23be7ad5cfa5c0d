// The lane-marking map: polylines (world frame) with their stable 64-bit ids and types,
// pre-resampled into DA-LMR points (Eq. 6) and indexed by a 2-D k-d tree, so that the map
// points within a radius are found in O(log n + k). Built once, immutable afterwards, and
// safe to share between threads as std::shared_ptr<const LaneMap> (queries are const and
// touch no mutable state).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lanegeo/core/da_lmr.hpp"
#include "lanegeo/core/marking.hpp"

namespace lanegeo::core {

struct LaneMapConfig {
  DalmrConfig dalmr;                           // resampling step and w (shared with detections)
  double min_segment_m = 0.01;                 // closer consecutive points are duplicates (m)
  std::size_t max_points_per_marking = 200000; // cap after resampling (200 km at 1 m)
  double end_join_radius_m = 0.3;              // another marking this close to an end: joined (m)
  double max_dash_length_m = 15.0;             // longer Dashed markings are whole dashed lines (m)
};

/// Field-by-field equality (every field: the static_assert fails when one is added).
inline bool operator==(const LaneMapConfig& a, const LaneMapConfig& b) {
  static_assert(sizeof(LaneMapConfig) == sizeof(DalmrConfig) + 3 * sizeof(double) + sizeof(std::size_t),
                "LaneMapConfig changed: compare the new field here");
  return a.dalmr.resample_step_m == b.dalmr.resample_step_m &&
         a.dalmr.delta_angle_weight_m_per_rad == b.dalmr.delta_angle_weight_m_per_rad &&
         a.min_segment_m == b.min_segment_m && a.max_points_per_marking == b.max_points_per_marking &&
         a.end_join_radius_m == b.end_join_radius_m && a.max_dash_length_m == b.max_dash_length_m;
}
inline bool operator!=(const LaneMapConfig& a, const LaneMapConfig& b) { return !(a == b); }

/// Checks every field; throws std::invalid_argument "<context>: <prefix><field> must ...".
/// The one validator of the map section, used by LaneMap ("LaneMap", "") and by
/// validateConfig ("LocalizerConfig", "map.").
void validateLaneMapConfig(const LaneMapConfig& config, const std::string& context,
                           const std::string& prefix);

/// One map marking as stored: id, type and its range of DA-LMR points.
struct MapMarkingInfo {
  std::uint64_t id = 0;
  MarkingType type = MarkingType::Unknown;
  std::size_t first_point = 0;  // index into LaneMap::points()
  std::size_t point_count = 0;
};

/// One end of a map marking: end point, unit direction out of the line, and whether it is a
/// free end, i.e. where the paint ends: not when another marking lies within
/// LaneMapConfig::end_join_radius_m (two ways of one painted line meet there, as Lanelet2
/// maps split lines at lanelets), and not the end of a Dashed marking unless the map draws
/// dashes one by one: the median length of its Dashed markings and this marking's length are
/// at most LaneMapConfig::max_dash_length_m. A dashed line drawn as one polyline (Lanelet2)
/// ends anywhere in its dash pattern, and so does each of its short pieces.
struct MapEnd {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d outward = Eigen::Vector2d::UnitX();
  bool free = true;
};

class LaneMap {
 public:
  /// Builds the map. Throws std::invalid_argument for an invalid config (naming the field).
  /// Markings with fewer than 2 usable points are skipped and reported in warnings().
  LaneMap(const std::vector<MapMarking>& markings, const LaneMapConfig& config = {});
  ~LaneMap();
  LaneMap(const LaneMap&) = delete;
  LaneMap& operator=(const LaneMap&) = delete;

  static std::shared_ptr<const LaneMap> build(const std::vector<MapMarking>& markings,
                                              const LaneMapConfig& config = {});
  /// The number of DA-LMR points the map of `markings` would hold (points().size()), each
  /// marking cleaned and resampled as the constructor does, one at a time, nothing kept and
  /// no index built: a caller can refuse a map that is too large before building it.
  static std::size_t countPoints(const std::vector<MapMarking>& markings, const LaneMapConfig& config = {});

  const LaneMapConfig& config() const { return config_; }
  const std::vector<DalmrPoint>& points() const { return points_; }
  const std::vector<MapMarkingInfo>& markings() const { return markings_; }
  /// Index into markings() of the marking a point belongs to (DalmrPoint::polyline).
  const MapMarkingInfo& markingOf(std::size_t point_index) const {
    return markings_[points_[point_index].polyline];
  }
  /// The two ends (first point, last point) of marking `marking_index`.
  const std::array<MapEnd, 2>& endsOf(std::size_t marking_index) const { return ends_[marking_index]; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  bool empty() const { return points_.empty(); }

  /// Appends to `out` the indices of all points within `radius_m` of `centre` (any order).
  /// O(log n + k) through the k-d tree.
  void radiusQuery(const Eigen::Vector2d& centre, double radius_m,
                   std::vector<std::uint32_t>& out) const;

 private:
  struct Index;
  void markJoinedEnds();
  LaneMapConfig config_;
  std::vector<DalmrPoint> points_;
  std::vector<MapMarkingInfo> markings_;
  std::vector<std::array<MapEnd, 2>> ends_;  // per marking
  std::vector<std::string> warnings_;
  std::unique_ptr<Index> index_;
};

}  // namespace lanegeo::core
