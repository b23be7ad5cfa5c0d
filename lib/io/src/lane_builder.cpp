#include "lane_builder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <unordered_map>

#include "lanegeo/io/io_error.hpp"

namespace lanegeo::io::detail {
namespace {

using core::Polyline2;

void reverse(Polyline2& line) { std::reverse(line.begin(), line.end()); }

/// Sum of the z components of tangent x (left - right) along the centre: > 0 when the left
/// bound is on the left of the driving direction.
double leftSideScore(const Polyline2& left, const Polyline2& right) {
  const std::size_t n = 8;
  const Polyline2 l = resampleByFraction(left, n);
  const Polyline2 r = resampleByFraction(right, n);
  double score = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Eigen::Vector2d tangent = (l[i + 1] + r[i + 1] - l[i] - r[i]) * 0.5;
    const Eigen::Vector2d across = (l[i] + l[i + 1] - r[i] - r[i + 1]) * 0.5;
    score += tangent.x() * across.y() - tangent.y() * across.x();
  }
  return score;
}

void orient(RawLanelet& lanelet) {
  const Polyline2& l = lanelet.left;
  Polyline2& r = lanelet.right;
  const double same = (l.front() - r.front()).norm() + (l.back() - r.back()).norm();
  const double crossed = (l.front() - r.back()).norm() + (l.back() - r.front()).norm();
  if (crossed < same) reverse(r);
  if (leftSideScore(lanelet.left, lanelet.right) < 0.0) {
    reverse(lanelet.left);
    reverse(lanelet.right);
  }
  if (lanelet.centre && lanelet.centre->size() >= 2) {
    const Eigen::Vector2d start = (lanelet.left.front() + lanelet.right.front()) * 0.5;
    if ((lanelet.centre->back() - start).norm() < (lanelet.centre->front() - start).norm()) {
      reverse(*lanelet.centre);
    }
  }
}

/// Points of the computed centre line: spacing <= spacing_m along the longer bound;
/// saturated (an infinite or huge length) so that the caller's limit refuses it.
std::size_t centrePoints(const Polyline2& left, const Polyline2& right, double spacing_m) {
  const double length = std::max(polylineLength(left), polylineLength(right));
  const double segments = std::ceil(length / std::max(spacing_m, 1e-3));
  if (!(segments < 1e15)) return std::numeric_limits<std::size_t>::max();
  return static_cast<std::size_t>(std::max(segments, 1.0)) + 1;
}

Polyline2 computeCentre(const Polyline2& left, const Polyline2& right, std::size_t n) {
  const Polyline2 l = resampleByFraction(left, n);
  const Polyline2 r = resampleByFraction(right, n);
  Polyline2 centre(n);
  for (std::size_t i = 0; i < n; ++i) centre[i] = (l[i] + r[i]) * 0.5;
  return centre;
}

/// Hash grid of lane start points (by left-bound start) for the successor search.
class StartIndex {
 public:
  explicit StartIndex(double cell_m) : cell_m_(std::max(cell_m, 1e-3)) {}
  void add(const Eigen::Vector2d& p, std::size_t lane) { cells_[key(cellOf(p))].push_back(lane); }
  template <typename F>
  void near(const Eigen::Vector2d& p, F&& visit) const {
    const auto [cx, cy] = cellOf(p);
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const auto it = cells_.find(key({cx + dx, cy + dy}));
        if (it == cells_.end()) continue;
        for (const std::size_t lane : it->second) visit(lane);
      }
    }
  }

 private:
  std::pair<std::int64_t, std::int64_t> cellOf(const Eigen::Vector2d& p) const {
    return {cellIndex(p.x()), cellIndex(p.y())};
  }
  /// floor(v / cell) as an integer, saturated: a map's coordinates can be anything finite
  /// (fuzz_osm_map: 1.46e22 m), and a double outside int64's range has no conversion
  /// (undefined behaviour); such far points share the edge cells, non-finite ones cell 0.
  std::int64_t cellIndex(double v) const {
    constexpr double kLimit = 4.0e18;  // inside ±2^63, and ±1 (the neighbour cells) stays inside
    const double c = std::floor(v / cell_m_);
    if (std::isnan(c)) return 0;
    return static_cast<std::int64_t>(std::clamp(c, -kLimit, kLimit));
  }
  static std::uint64_t key(std::pair<std::int64_t, std::int64_t> c) {
    return (static_cast<std::uint64_t>(c.first) * 0x9E3779B97F4A7C15ULL) ^
           static_cast<std::uint64_t>(c.second);
  }
  double cell_m_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells_;
};

}  // namespace

double polylineLength(const Polyline2& line) {
  double length = 0.0;
  for (std::size_t i = 1; i < line.size(); ++i) length += (line[i] - line[i - 1]).norm();
  return length;
}

Polyline2 resampleByFraction(const Polyline2& line, std::size_t n) {
  n = std::max<std::size_t>(n, 2);
  Polyline2 out;
  out.reserve(n);
  const double total = polylineLength(line);
  if (line.size() < 2 || total <= 0.0) {
    out.assign(n, line.empty() ? Eigen::Vector2d::Zero() : line.front());
    return out;
  }
  std::size_t seg = 0;
  double seg_start = 0.0;  // arc length at line[seg]
  for (std::size_t i = 0; i < n; ++i) {
    const double s = total * static_cast<double>(i) / static_cast<double>(n - 1);
    // Advance to the segment holding s; bounded by the number of segments.
    while (seg + 2 < line.size() && seg_start + (line[seg + 1] - line[seg]).norm() < s) {
      seg_start += (line[seg + 1] - line[seg]).norm();
      ++seg;
    }
    const double seg_len = (line[seg + 1] - line[seg]).norm();
    const double t = seg_len > 0.0 ? std::clamp((s - seg_start) / seg_len, 0.0, 1.0) : 0.0;
    out.push_back(line[seg] + t * (line[seg + 1] - line[seg]));
  }
  out.front() = line.front();
  out.back() = line.back();
  return out;
}

std::vector<Lane> buildLanes(std::vector<RawLanelet> lanelets, const LaneBuildSettings& settings,
                             const std::string& file, std::vector<std::string>& warnings) {
  const auto too_long = [&](const RawLanelet& raw) {
    const double length = std::max(polylineLength(raw.left), polylineLength(raw.right));
    if (length <= settings.max_lanelet_length_m) return false;
    warnings.push_back(file + ": lanelet " + std::to_string(raw.id) + ": a bound of " +
                       std::to_string(length) + " m, longer than max_lanelet_length_m = " +
                       std::to_string(settings.max_lanelet_length_m) + " m: skipped");
    return true;
  };
  lanelets.erase(std::remove_if(lanelets.begin(), lanelets.end(), too_long), lanelets.end());
  std::vector<Lane> lanes;
  lanes.reserve(lanelets.size());
  std::size_t computed_points = 0;  // <= settings.max_centre_points
  for (RawLanelet& raw : lanelets) {
    orient(raw);
    Lane lane;
    lane.id = raw.id;
    lane.bidirectional = raw.bidirectional;
    if (raw.centre && raw.centre->size() >= 2) {
      lane.centre = *raw.centre;
    } else {
      const std::size_t n = centrePoints(raw.left, raw.right, settings.centre_spacing_m);
      if (n > settings.max_centre_points - computed_points) {
        throw IoError(file, "lanelet " + std::to_string(raw.id),
                      "its centre line at " + std::to_string(settings.centre_spacing_m) +
                          " m spacing would take the map's computed centre-line points above " +
                          std::to_string(settings.max_centre_points) + " (max_centre_points)");
      }
      computed_points += n;
      lane.centre = computeCentre(raw.left, raw.right, n);
    }
    lane.left = std::move(raw.left);
    lane.right = std::move(raw.right);
    if (raw.successors) lane.successors = *raw.successors;
    lanes.push_back(std::move(lane));
  }
  const double tol = settings.successor_tolerance_m;
  StartIndex starts(std::max(tol, 0.5));
  for (std::size_t i = 0; i < lanes.size(); ++i) starts.add(lanes[i].left.front(), i);
  for (std::size_t i = 0; i < lanes.size(); ++i) {
    if (lanelets[i].successors) continue;
    Lane& lane = lanes[i];
    const Eigen::Vector2d& end_l = lane.left.back();
    const Eigen::Vector2d& end_r = lane.right.back();
    starts.near(end_l, [&](std::size_t j) {
      if (j == i) return;
      const Lane& next = lanes[j];
      if ((next.left.front() - end_l).norm() <= tol && (next.right.front() - end_r).norm() <= tol)
        lane.successors.push_back(next.id);
    });
  }
  // Two-way successors: lane j driven backwards starts at its stored ends, with its right
  // bound's end on the left (j.right.back, j.left.back).
  StartIndex reversed_starts(std::max(tol, 0.5));
  for (std::size_t j = 0; j < lanes.size(); ++j) {
    if (lanes[j].bidirectional) reversed_starts.add(lanes[j].right.back(), j);
  }
  for (std::size_t i = 0; i < lanes.size(); ++i) {
    if (lanelets[i].successors) continue;
    Lane& lane = lanes[i];
    reversed_starts.near(lane.left.back(), [&](std::size_t j) {
      if (j == i) return;
      const Lane& next = lanes[j];
      if ((next.right.back() - lane.left.back()).norm() <= tol &&
          (next.left.back() - lane.right.back()).norm() <= tol)
        lane.successors.push_back(next.id);
    });
    std::sort(lane.successors.begin(), lane.successors.end());
    lane.successors.erase(std::unique(lane.successors.begin(), lane.successors.end()),
                          lane.successors.end());
  }
  return lanes;
}

}  // namespace lanegeo::io::detail
