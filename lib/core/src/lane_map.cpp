#include "lanegeo/core/lane_map.hpp"

#include <algorithm>
#include <cmath>
#include <nanoflann.hpp>
#include <stdexcept>
#include <utility>

#include "lanegeo/core/polyline.hpp"

namespace lanegeo::core {

namespace {
/// nanoflann dataset adaptor over the DA-LMR point positions (2-D; the k-d tree indexes the
/// plane only: radius queries are planar, the Δα coordinate is compared afterwards).
struct PointCloudAdaptor {
  const std::vector<DalmrPoint>* points = nullptr;
  std::size_t kdtree_get_point_count() const { return points->size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const {
    return dim == 0 ? (*points)[i].position.x() : (*points)[i].position.y();
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};
using KdTree = nanoflann::KDTreeSingleIndexAdaptor<
    nanoflann::L2_Simple_Adaptor<double, PointCloudAdaptor>, PointCloudAdaptor, 2, std::uint32_t>;
}  // namespace

/// nanoflann's radius result set appending the indices straight to the caller's vector, in
/// the order the search finds them (as RadiusResultSet with its own pair vector did): no
/// buffer of its own, so a query allocates nothing once `out` has the capacity.
struct AppendResultSet {
  double radius_sq;
  std::vector<std::uint32_t>& out;
  std::size_t size() const { return out.size(); }
  static bool full() { return true; }
  bool addPoint(double dist_sq, std::uint32_t index) {
    if (dist_sq < radius_sq) out.push_back(index);
    return true;
  }
  double worstDist() const { return radius_sq; }
};

struct LaneMap::Index {
  PointCloudAdaptor adaptor;
  std::unique_ptr<KdTree> tree;
};

void validateLaneMapConfig(const LaneMapConfig& c, const std::string& context,
                           const std::string& prefix) {
  const auto require = [&](bool ok, const char* field, const char* what) {
    if (!ok) throw std::invalid_argument(context + ": " + prefix + field + " " + what);
  };
  require(std::isfinite(c.dalmr.resample_step_m) && c.dalmr.resample_step_m > 0.0,
          "dalmr.resample_step_m", "must be > 0");
  require(std::isfinite(c.dalmr.delta_angle_weight_m_per_rad) && c.dalmr.delta_angle_weight_m_per_rad >= 0.0,
          "dalmr.delta_angle_weight_m_per_rad", "must be >= 0");
  require(std::isfinite(c.min_segment_m) && c.min_segment_m >= 0.0, "min_segment_m", "must be >= 0");
  require(c.max_points_per_marking >= 2, "max_points_per_marking", "must be >= 2");
  require(std::isfinite(c.end_join_radius_m) && c.end_join_radius_m >= 0.0, "end_join_radius_m",
          "must be >= 0");
  require(std::isfinite(c.max_dash_length_m) && c.max_dash_length_m >= 0.0, "max_dash_length_m",
          "must be >= 0");
}

LaneMap::~LaneMap() = default;

LaneMap::LaneMap(const std::vector<MapMarking>& markings, const LaneMapConfig& config)
    : config_(config), index_(std::make_unique<Index>()) {
  validateLaneMapConfig(config, "LaneMap", "");
  std::vector<double> dashed_lengths;
  for (const MapMarking& m : markings) {
    const CleanedPolyline clean = cleanPolyline(m.points, config.min_segment_m);
    if (clean.dropped_non_finite > 0)
      warnings_.push_back("marking " + std::to_string(m.id) + ": dropped " +
                          std::to_string(clean.dropped_non_finite) + " non-finite points");
    if (clean.points.size() < 2) {
      warnings_.push_back("marking " + std::to_string(m.id) + ": skipped, fewer than 2 usable points");
      continue;
    }
    const auto index = static_cast<std::uint32_t>(markings_.size());
    std::vector<DalmrPoint> pts =
        dalmrPoints(clean.points, index, config.dalmr, config.max_points_per_marking, m.type);
    if (pts.size() >= config.max_points_per_marking)
      warnings_.push_back("marking " + std::to_string(m.id) + ": cut at max_points_per_marking");
    markings_.push_back({m.id, m.type, points_.size(), pts.size()});
    const Polyline2& cp = clean.points;
    const double length = polylineLength(cp);
    if (m.type == MarkingType::Dashed) dashed_lengths.push_back(length);
    const bool paint_ends = m.type != MarkingType::Dashed || length <= config.max_dash_length_m;
    const std::array<Eigen::Vector2d, 2> out = outwardEndDirections(cp);
    ends_.push_back({MapEnd{cp.front(), out[0], paint_ends}, MapEnd{cp.back(), out[1], paint_ends}});
    points_.insert(points_.end(), pts.begin(), pts.end());
  }
  if (points_.size() >= static_cast<std::size_t>(UINT32_MAX))
    throw std::invalid_argument("LaneMap: more than 2^32 - 1 DA-LMR points");
  index_->adaptor.points = &points_;
  index_->tree = std::make_unique<KdTree>(2, index_->adaptor,
                                          nanoflann::KDTreeSingleIndexAdaptorParams(16));
  if (!points_.empty()) index_->tree->buildIndex();
  if (!dashed_lengths.empty()) {  // dashed lines drawn whole: none of their ends is paint
    auto mid = dashed_lengths.begin() + static_cast<std::ptrdiff_t>(dashed_lengths.size() / 2);
    std::nth_element(dashed_lengths.begin(), mid, dashed_lengths.end());
    if (*mid > config.max_dash_length_m) {
      for (std::size_t k = 0; k < markings_.size(); ++k) {
        if (markings_[k].type == MarkingType::Dashed) ends_[k][0].free = ends_[k][1].free = false;
      }
    }
  }
  markJoinedEnds();
}

void LaneMap::markJoinedEnds() {
  // An end within the join radius of another marking's line is where two ways of one line
  // meet (or where a line runs into another): not a free end. The distance is to the line
  // (its resampled segments, plus the stretch from the last sample to its end point, which
  // resampling may drop), not to its samples alone: those are up to a step apart.
  const double r = config_.end_join_radius_m;
  if (!(r > 0.0)) return;
  const auto segmentDistance = [](const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                  const Eigen::Vector2d& b) {
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (a + t * ab - p).norm();
  };
  std::vector<std::uint32_t> near;
  for (std::size_t m = 0; m < ends_.size(); ++m) {
    for (MapEnd& end : ends_[m]) {
      near.clear();  // segments are at most one step long: both their points are this near
      radiusQuery(end.position, r + config_.dalmr.resample_step_m, near);
      for (const std::uint32_t i : near) {
        const std::uint32_t k = points_[i].polyline;
        if (k == m) continue;
        const MapMarkingInfo& info = markings_[k];
        const bool last = i + 1 == info.first_point + info.point_count;
        const Eigen::Vector2d& a = points_[i].position;
        Eigen::Vector2d b = last ? ends_[k][1].position : points_[i + 1].position;
        if (last && (b - a).norm() > config_.dalmr.resample_step_m) b = a;  // cut marking
        if (segmentDistance(end.position, a, b) <= r) {
          end.free = false;
          break;
        }
      }
    }
  }
}

std::shared_ptr<const LaneMap> LaneMap::build(const std::vector<MapMarking>& markings,
                                              const LaneMapConfig& config) {
  return std::make_shared<const LaneMap>(markings, config);
}

std::size_t LaneMap::countPoints(const std::vector<MapMarking>& markings, const LaneMapConfig& config) {
  std::size_t count = 0;
  for (const MapMarking& m : markings) {
    const CleanedPolyline clean = cleanPolyline(m.points, config.min_segment_m);
    if (clean.points.size() < 2) continue;  // skipped by the constructor too
    count += resamplePolyline(clean.points, config.dalmr.resample_step_m, config.max_points_per_marking)
                 .size();
  }
  return count;
}

void LaneMap::radiusQuery(const Eigen::Vector2d& centre, double radius_m,
                          std::vector<std::uint32_t>& out) const {
  if (points_.empty() || !(radius_m > 0.0) || !centre.allFinite()) return;
  AppendResultSet result{radius_m * radius_m, out};
  const double query[2] = {centre.x(), centre.y()};
  index_->tree->findNeighbors(result, query, nanoflann::SearchParams(32, 0.0F, false));
}

}  // namespace lanegeo::core
