#include "lane_graph.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace lanegeo::sim {
namespace {
using geom::Vec2;

std::int64_t cellKey(std::int64_t cx, std::int64_t cy) { return cx * 4000037LL + cy; }

std::int64_t cellOf(double v, double cell_m) { return static_cast<std::int64_t>(std::floor(v / cell_m)); }

// A lane's centre line; when the map gives only the bounds, their pointwise middle.
core::Polyline2 centreOf(const io::Lane& lane) {
  if (lane.centre.size() >= 2) return lane.centre;
  if (lane.left.size() < 2 || lane.right.size() < 2) return {};
  const double len = std::max(geom::length(lane.left), geom::length(lane.right));
  const auto n = static_cast<std::size_t>(std::clamp(std::ceil(len / 1.0), 1.0, 100000.0));
  const auto cl = geom::cumulativeLengths(lane.left), cr = geom::cumulativeLengths(lane.right);
  core::Polyline2 centre;
  for (std::size_t i = 0; i <= n; ++i) {
    const double f = static_cast<double>(i) / static_cast<double>(n);
    centre.push_back(0.5 * (geom::pointAt(lane.left, cl, f * cl.back()) + geom::pointAt(lane.right, cr, f * cr.back())));
  }
  return centre;
}

Vec2 headingAtStart(const core::Polyline2& c) {
  return geom::tangentAt(c, geom::cumulativeLengths(c), 0.0);
}
Vec2 headingAtEnd(const core::Polyline2& c) {
  const auto cum = geom::cumulativeLengths(c);
  return geom::tangentAt(c, cum, cum.back());
}
}  // namespace

std::vector<std::size_t> LaneGraph::startsNear(const Vec2& p, double radius_m) const {
  std::vector<std::size_t> found;
  const std::int64_t reach = static_cast<std::int64_t>(std::ceil(radius_m / cell_m));
  const std::int64_t cx = cellOf(p.x(), cell_m), cy = cellOf(p.y(), cell_m);
  for (std::int64_t dx = -reach; dx <= reach; ++dx) {
    for (std::int64_t dy = -reach; dy <= reach; ++dy) {
      const std::int64_t key = cellKey(cx + dx, cy + dy);
      auto it = std::lower_bound(start_cells.begin(), start_cells.end(), std::make_pair(key, std::size_t{0}));
      for (; it != start_cells.end() && it->first == key; ++it) {
        if ((traversals[it->second].centre.front() - p).norm() <= radius_m) found.push_back(it->second);
      }
    }
  }
  std::sort(found.begin(), found.end());
  return found;
}

// How much of each traversal runs along painted markings (routes prefer those: the paper's
// drives stayed where the map had been annotated).
void markCoverage(const io::MapData& map, double radius_m, LaneGraph& g) {
  const double cell = std::max(1.0, radius_m);
  std::unordered_map<std::int64_t, std::vector<Vec2>> grid;
  for (const auto& m : map.markings) {
    if (m.points.size() < 2) continue;
    for (const Vec2& p : geom::resample(m.points, 2.0)) grid[cellKey(cellOf(p.x(), cell), cellOf(p.y(), cell))].push_back(p);
  }
  for (Traversal& t : g.traversals) {
    const core::Polyline2 samples = geom::resample(t.centre, 5.0);
    std::size_t marked = 0;
    for (const Vec2& p : samples) {
      bool found = false;
      const std::int64_t cx = cellOf(p.x(), cell), cy = cellOf(p.y(), cell);
      for (std::int64_t dx = -1; dx <= 1 && !found; ++dx) {
        for (std::int64_t dy = -1; dy <= 1 && !found; ++dy) {
          const auto it = grid.find(cellKey(cx + dx, cy + dy));
          if (it == grid.end()) continue;
          for (const Vec2& q : it->second) if ((q - p).norm() <= radius_m) { found = true; break; }
        }
      }
      marked += found ? 1 : 0;
    }
    t.marked_fraction = samples.empty() ? 0.0 : static_cast<double>(marked) / static_cast<double>(samples.size());
  }
}

LaneGraph buildLaneGraph(const io::MapData& map, double join_tolerance_m, double max_heading_change_deg,
                         double marked_radius_m) {
  LaneGraph g;
  std::unordered_map<std::uint64_t, std::size_t> forward_of;  // lane id -> forward traversal
  for (const io::Lane& lane : map.lanes) {
    core::Polyline2 centre = centreOf(lane);
    const double len = centre.size() >= 2 ? geom::length(centre) : 0.0;
    if (len < 0.1) {
      g.warnings.push_back("lane " + std::to_string(lane.id) + ": no usable centre line or bounds, skipped");
      continue;
    }
    for (int dir = 0; dir < (lane.bidirectional ? 2 : 1); ++dir) {
      Traversal t;
      t.lane_id = lane.id;
      t.reversed = dir == 1;
      t.centre = t.reversed ? geom::reversedLine(centre) : centre;
      t.length_m = len;
      t.start_heading = headingAtStart(t.centre);
      t.end_heading = headingAtEnd(t.centre);
      if (!t.reversed) forward_of[lane.id] = g.traversals.size();
      g.traversals.push_back(std::move(t));
    }
  }
  g.cell_m = std::max(10.0, join_tolerance_m);
  for (std::size_t i = 0; i < g.traversals.size(); ++i) {
    const Vec2& p = g.traversals[i].centre.front();
    g.start_cells.emplace_back(cellKey(cellOf(p.x(), g.cell_m), cellOf(p.y(), g.cell_m)), i);
  }
  std::sort(g.start_cells.begin(), g.start_cells.end());
  const double cos_max = std::cos(max_heading_change_deg * 3.14159265358979323846 / 180.0);
  // Declared successors (forward traversals only), if they really start where this lane ends:
  // a route never jumps.
  const double declared_tolerance_m = std::max(2.0, join_tolerance_m);
  for (const io::Lane& lane : map.lanes) {
    const auto it = forward_of.find(lane.id);
    if (it == forward_of.end()) continue;
    Traversal& t = g.traversals[it->second];
    for (std::uint64_t s : lane.successors) {
      const auto jt = forward_of.find(s);
      if (jt == forward_of.end()) continue;
      if ((g.traversals[jt->second].centre.front() - t.centre.back()).norm() <= declared_tolerance_m) {
        t.successors.push_back(jt->second);
      }
    }
  }
  for (std::size_t i = 0; i < g.traversals.size(); ++i) {  // geometric successors
    Traversal& t = g.traversals[i];
    for (std::size_t j : g.startsNear(t.centre.back(), join_tolerance_m)) {
      const Traversal& u = g.traversals[j];
      if (j == i || (u.lane_id == t.lane_id && u.reversed != t.reversed)) continue;  // no U-turn on a lane
      if (t.end_heading.dot(u.start_heading) >= cos_max) t.successors.push_back(j);
    }
    std::sort(t.successors.begin(), t.successors.end());
    t.successors.erase(std::unique(t.successors.begin(), t.successors.end()), t.successors.end());
  }
  markCoverage(map, marked_radius_m, g);
  return g;
}

}  // namespace lanegeo::sim
