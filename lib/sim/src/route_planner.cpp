#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "lane_graph.hpp"
#include "lanegeo/sim/rng.hpp"
#include "lanegeo/sim/route.hpp"
#include "polyline_ops.hpp"

namespace lanegeo::sim {
namespace {
using geom::Vec2;
constexpr double kTurnaroundMinArmM = 5.0;  // a turnaround swings at least this far out
constexpr double kMarkedTier = 0.2;         // lanes with less marked length count as unmarked
constexpr double kGoodMarkedShare = 0.8;    // a random start this marked is kept at once

double headingSpread(const LaneGraph& g, const std::vector<std::size_t>& succ) {
  double spread = 0.0;
  for (std::size_t a = 0; a < succ.size(); ++a) {
    for (std::size_t b = a + 1; b < succ.size(); ++b) {
      const Vec2& ha = g.traversals[succ[a]].end_heading;
      const Vec2& hb = g.traversals[succ[b]].end_heading;
      spread = std::max(spread, std::abs(std::atan2(ha.x() * hb.y() - ha.y() * hb.x(), ha.dot(hb))));
    }
  }
  return spread;
}

// Marked lanes first (when config.prefer_marked_lanes), then the least visited
// (prefer_unvisited), ties broken at random.
std::size_t choose(const LaneGraph& g, const std::vector<std::size_t>& cands, const std::vector<int>& visits,
                   const RouteConfig& config, Rng& rng) {
  auto tier = [&](std::size_t c) {
    const int unmarked = config.prefer_marked_lanes && g.traversals[c].marked_fraction < kMarkedTier ? 1 : 0;
    return std::make_pair(unmarked, config.prefer_unvisited ? visits[c] : 0);
  };
  auto least = tier(cands.front());
  for (std::size_t c : cands) least = std::min(least, tier(c));
  std::vector<std::size_t> best;
  for (std::size_t c : cands) if (tier(c) == least) best.push_back(c);
  return best[rng.index(best.size())];
}

void append(PlannedRoute& r, const core::Polyline2& pts, std::uint64_t lane_id) {
  for (const Vec2& p : pts) {
    if (!r.path.empty()) {
      const double d = (p - r.path.back()).norm();
      if (d < 1e-6) continue;
      r.segment_lane_ids.push_back(lane_id);
      r.length_m += d;
    }
    r.path.push_back(p);
  }
}

// Drives from traversal `current` until the asked length, a dead end with nothing nearby, or
// the step limit.
PlannedRoute driveFrom(const LaneGraph& g, std::size_t current, const RouteConfig& config,
                       double junction_min_heading_spread_deg, Rng& rng) {
  PlannedRoute route;
  route.warnings = g.warnings;
  const double target_m = config.length_km * 1000.0;
  const double spread_rad = junction_min_heading_spread_deg * 3.14159265358979323846 / 180.0;
  std::vector<int> visits(g.traversals.size(), 0);
  double last_marked_fraction = 0.0;
  for (int step = 0; step < config.max_lane_steps; ++step) {
    const Traversal& t = g.traversals[current];
    append(route, t.centre, t.lane_id);
    route.marked_length_m += t.length_m * t.marked_fraction;
    last_marked_fraction = t.marked_fraction;
    route.lane_ids.push_back(t.lane_id);
    ++visits[current];
    if (route.length_m >= target_m) break;
    if (!t.successors.empty()) {
      if (t.successors.size() >= 2 && headingSpread(g, t.successors) > spread_rad) {
        route.junction_s_m.push_back(route.length_m);
      }
      current = choose(g, t.successors, visits, config, rng);
      continue;
    }
    // Dead end: turn around onto a lane starting nearby (the least driven; a two-way lane's
    // own reverse direction counts), never the same traversal again.
    std::vector<std::size_t> near;
    for (std::size_t j : g.startsNear(t.centre.back(), config.turnaround_search_radius_m)) {
      if (j != current) near.push_back(j);
    }
    if (near.empty()) {
      route.stopped_early = true;
      route.warnings.push_back("route: dead end at lane " + std::to_string(t.lane_id) + " after " +
                               std::to_string(route.length_m) + " m with no lane starting within " +
                               std::to_string(config.turnaround_search_radius_m) + " m; drive stopped early");
      break;
    }
    const std::size_t next = choose(g, near, visits, config, rng);
    const Traversal& u = g.traversals[next];
    const Vec2 p0 = t.centre.back(), p1 = u.centre.front();
    core::Polyline2 turn = geom::bezierConnector(p0, t.end_heading, p1, u.start_heading, 0.5);
    if ((p1 - p0).norm() < 2.0 * kTurnaroundMinArmM) {  // tight U-turn: swing out past the lane end
      const Vec2 c0 = p0 + kTurnaroundMinArmM * t.end_heading, c1 = p1 - kTurnaroundMinArmM * u.start_heading;
      turn.clear();
      for (int i = 0; i <= 40; ++i) {
        const double s = i / 40.0, v = 1.0 - s;
        turn.push_back(v * v * v * p0 + 3.0 * v * v * s * c0 + 3.0 * v * s * s * c1 + s * s * s * p1);
      }
    }
    append(route, turn, 0);
    ++route.turnarounds;
    current = next;
  }
  if (route.length_m < target_m && !route.stopped_early) {
    route.stopped_early = true;
    route.warnings.push_back("route: lane step limit reached after " + std::to_string(route.length_m) + " m");
  }
  if (route.length_m > target_m) {  // cut to the asked length
    const auto cum = geom::cumulativeLengths(route.path);
    std::size_t keep = 1;
    while (keep < cum.size() && cum[keep] < target_m) ++keep;
    const Vec2 end = geom::pointAt(route.path, cum, target_m);
    const std::uint64_t cut_lane = route.segment_lane_ids[std::min(keep - 1, route.segment_lane_ids.size() - 1)];
    route.path.resize(keep);
    route.segment_lane_ids.resize(keep - 1);
    if ((end - route.path.back()).norm() > 1e-9) {
      route.path.push_back(end);
      route.segment_lane_ids.push_back(cut_lane);
    }
    route.marked_length_m -= (route.length_m - target_m) * last_marked_fraction;
    route.length_m = target_m;
    while (!route.junction_s_m.empty() && route.junction_s_m.back() > target_m) route.junction_s_m.pop_back();
  }
  return route;
}

}  // namespace

PlannedRoute planRoute(const io::MapData& map, const RouteConfig& config,
                       double junction_min_heading_spread_deg, std::uint64_t seed) {
  const LaneGraph g = buildLaneGraph(map, config.successor_join_tolerance_m,
                                     config.successor_max_heading_change_deg, config.marked_lane_radius_m);
  if (g.traversals.empty()) {
    throw std::invalid_argument("planRoute: the map has no drivable lane with a usable centre line (" +
                                std::to_string(map.lanes.size()) + " lanes given)");
  }
  Rng rng = makeRng(seed, RngStream::Route);
  if (config.start_lane_id != 0) {
    const auto it = std::find_if(g.traversals.begin(), g.traversals.end(),
                                 [&](const Traversal& t) { return t.lane_id == config.start_lane_id; });
    if (it == g.traversals.end()) {
      throw std::invalid_argument("planRoute: start_lane_id " + std::to_string(config.start_lane_id) +
                                  " is not a drivable lane of the map");
    }
    return driveFrom(g, static_cast<std::size_t>(it - g.traversals.begin()), config,
                     junction_min_heading_spread_deg, rng);
  }
  // Random start. On open or fragmented lane graphs (a motorway piece, separate scenes) a
  // random lane may lead to a dead end soon: try a few random starts, keep the first that
  // reaches the asked length, else the longest.
  // Lanes nothing leads into (where an open road begins) are tried first, half of the attempts.
  std::vector<bool> has_predecessor(g.traversals.size(), false);
  for (const Traversal& t : g.traversals) for (std::size_t s : t.successors) has_predecessor[s] = true;
  std::vector<std::size_t> sources, marked;
  for (std::size_t i = 0; i < g.traversals.size(); ++i) {
    if (!has_predecessor[i]) sources.push_back(i);
    if (g.traversals[i].marked_fraction >= kMarkedTier) marked.push_back(i);
  }
  if (config.prefer_marked_lanes) {  // marked sources, if the map has any
    std::vector<std::size_t> marked_sources;
    for (std::size_t i : sources) if (g.traversals[i].marked_fraction >= kMarkedTier) marked_sources.push_back(i);
    if (!marked_sources.empty()) sources.swap(marked_sources);
  } else {
    marked.clear();
  }
  const std::vector<std::size_t>& anywhere = marked;
  PlannedRoute best;
  for (int attempt = 0; attempt < config.max_start_attempts; ++attempt) {
    const bool from_source = !sources.empty() && attempt < config.max_start_attempts / 2;
    const std::size_t start = from_source        ? sources[rng.index(sources.size())]
                              : anywhere.empty() ? rng.index(g.traversals.size())
                                                 : anywhere[rng.index(anywhere.size())];
    PlannedRoute r = driveFrom(g, start, config, junction_min_heading_spread_deg, rng);
    // The most marked route (prefer_marked_lanes), else the longest; on a tie, one that
    // reaches the length. A route that reaches it along markings for kGoodMarkedShare of
    // its length ends the search (the first one to reach it may run mostly unmarked).
    const auto key = [&](const PlannedRoute& x) {
      return std::make_pair(config.prefer_marked_lanes ? x.marked_length_m : x.length_m, x.stopped_early ? 0 : 1);
    };
    if (attempt == 0 || key(r) > key(best)) best = std::move(r);
    if (best.stopped_early) continue;
    if (!config.prefer_marked_lanes || best.marked_length_m >= kGoodMarkedShare * best.length_m) break;
  }
  if (best.stopped_early) {
    best.warnings.push_back("route: no start among " + std::to_string(config.max_start_attempts) +
                            " random lanes gives " + std::to_string(config.length_km) + " km; kept the one with the most marked length (" +
                            std::to_string(best.length_m) + " m)");
  }
  return best;
}

}  // namespace lanegeo::sim
