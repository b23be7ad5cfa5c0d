#include "network_builder.hpp"

#include <algorithm>
#include <cmath>

namespace lanegeo::sim {
namespace {
using geom::Vec2;
constexpr double kPi = 3.14159265358979323846;
constexpr double kStraightMaxTurnRad = 35.0 * kPi / 180.0;  // |turn| below: a straight move
constexpr double kTurnMaxRad = 150.0 * kPi / 180.0;         // |turn| above: not a legal move
constexpr double kStopLineSetbackM = 1.0;                   // stop line this far before lane end

double signedTurn(const Vec2& a, const Vec2& b) {
  return std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
}

std::size_t addLane(GeneratedNetwork& out, std::uint64_t& next_id, core::Polyline2 centre,
                    double width_m, double speed_mps) {
  io::Lane lane;
  lane.id = next_id++;
  lane.left = geom::offsetLine(centre, width_m / 2.0);
  lane.right = geom::offsetLine(centre, -width_m / 2.0);
  lane.centre = std::move(centre);
  out.lane_speed_limits_mps[lane.id] = speed_mps;
  out.map.lanes.push_back(std::move(lane));
  return out.map.lanes.size() - 1;
}

void addMarking(GeneratedNetwork& out, std::uint64_t& next_id, core::MarkingType type,
                core::Polyline2 points, const DashPattern& dashes) {
  core::MapMarking m;
  m.id = next_id++;
  m.type = type;
  m.points = std::move(points);
  if (type == core::MarkingType::Dashed) out.dash_patterns.by_marking_id[m.id] = dashes;
  out.map.markings.push_back(std::move(m));
}
}  // namespace

NetworkBuilder::NetworkBuilder(double point_step_m, double junction_min_radius_m,
                               double corner_radius_m)
    : point_step_m_(point_step_m),
      junction_min_radius_m_(junction_min_radius_m),
      corner_radius_m_(corner_radius_m) {}

int NetworkBuilder::addNode(const Vec2& position) {
  nodes_.push_back(position);
  return static_cast<int>(nodes_.size()) - 1;
}

void NetworkBuilder::addRoad(int from, int to, core::Polyline2 centre,
                             const RoadProfileConfig& profile, RoadKind kind) {
  roads_.push_back({from, to, std::move(centre), profile, kind});
}

double NetworkBuilder::halfWidth(const RoadProfileConfig& p) const {
  return p.median_width_m / 2.0 + p.lanes_per_direction * p.lane_width_m;
}

void NetworkBuilder::build(GeneratedNetwork& out) const {
  std::uint64_t next_lane_id = 1000001 + out.map.lanes.size();
  std::uint64_t next_marking_id = 1 + out.map.markings.size();
  // 1. Arms of every node, and the radius at which roads stop at a junction.
  std::vector<std::vector<Arm>> arms(nodes_.size());
  for (std::size_t r = 0; r < roads_.size(); ++r) {
    const auto& c = roads_[r].centre;
    arms[static_cast<std::size_t>(roads_[r].from)].push_back({r, true, geom::angleOf(c[1] - c[0])});
    arms[static_cast<std::size_t>(roads_[r].to)].push_back(
        {r, false, geom::angleOf(c[c.size() - 2] - c.back())});
  }
  std::vector<double> radius(nodes_.size(), 0.0);
  for (std::size_t n = 0; n < nodes_.size(); ++n) {
    std::sort(arms[n].begin(), arms[n].end(), [](const Arm& a, const Arm& b) { return a.angle < b.angle; });
    if (arms[n].size() < 2) continue;  // dead end: the road runs to the node
    for (const Arm& a : arms[n]) radius[n] = std::max(radius[n], halfWidth(roads_[a.road].profile));
    radius[n] = std::max(junction_min_radius_m_, radius[n] + corner_radius_m_);
  }
  // 2. Roads: trimmed alignment, longitudinal markings, lanes of both directions.
  std::vector<std::vector<ArmLanes>> arm_lanes(nodes_.size());
  for (std::size_t n = 0; n < nodes_.size(); ++n) arm_lanes[n].resize(arms[n].size());
  auto armSlot = [&](int node, std::size_t road, bool at_start) -> ArmLanes& {
    auto& list = arms[static_cast<std::size_t>(node)];
    for (std::size_t k = 0; k < list.size(); ++k) {
      if (list[k].road == road && list[k].at_start == at_start) return arm_lanes[static_cast<std::size_t>(node)][k];
    }
    return arm_lanes[static_cast<std::size_t>(node)].front();  // unreachable: every road end is an arm
  };
  for (std::size_t r = 0; r < roads_.size(); ++r) {
    const Road& road = roads_[r];
    const RoadProfileConfig& p = road.profile;
    const auto cum = geom::cumulativeLengths(road.centre);
    const double s0 = radius[static_cast<std::size_t>(road.from)];
    const double s1 = cum.back() - radius[static_cast<std::size_t>(road.to)];
    const core::Polyline2 centre = geom::subLine(road.centre, cum, s0, s1);
    const double inner = p.median_width_m / 2.0;
    if (p.median_width_m > 0.0) {  // divided road: solid inner edge of each carriageway
      addMarking(out, next_marking_id, core::MarkingType::Solid, geom::offsetLine(centre, inner), p.dashes);
      addMarking(out, next_marking_id, core::MarkingType::Solid, geom::offsetLine(centre, -inner), p.dashes);
    } else {
      addMarking(out, next_marking_id, p.centre_line_type, centre, p.dashes);
    }
    for (int k = 1; k < p.lanes_per_direction; ++k) {
      for (double side : {1.0, -1.0}) {
        addMarking(out, next_marking_id, core::MarkingType::Dashed,
                   geom::offsetLine(centre, side * (inner + k * p.lane_width_m)), p.dashes);
      }
    }
    if (p.edge_lines) {
      for (double side : {1.0, -1.0}) {
        addMarking(out, next_marking_id, core::MarkingType::Solid,
                   geom::offsetLine(centre, side * halfWidth(p)), p.dashes);
      }
    }
    ArmLanes& at_from = armSlot(road.from, r, true);
    ArmLanes& at_to = armSlot(road.to, r, false);
    const core::Polyline2 back = geom::reversedLine(centre);
    for (int k = 0; k < p.lanes_per_direction; ++k) {  // k = 0: the lane next to the centre
      const double offset = -(inner + (k + 0.5) * p.lane_width_m);
      const std::size_t fwd = addLane(out, next_lane_id, geom::offsetLine(centre, offset), p.lane_width_m, p.speed_limit_mps);
      const std::size_t bwd = addLane(out, next_lane_id, geom::offsetLine(back, offset), p.lane_width_m, p.speed_limit_mps);
      at_from.outgoing.push_back(fwd);
      at_to.incoming.push_back(fwd);
      at_to.outgoing.push_back(bwd);
      at_from.incoming.push_back(bwd);
      if (road.kind == RoadKind::Rural) out.rural_lane_ids.push_back(out.map.lanes[fwd].id);
      if (road.kind == RoadKind::Motorway) {
        out.motorway_lane_ids.push_back(out.map.lanes[fwd].id);
        out.motorway_lane_ids.push_back(out.map.lanes[bwd].id);
      }
    }
    at_from.point = centre.front();
    at_from.outward = geom::tangentAt(centre, geom::cumulativeLengths(centre), 0.0);
    at_to.point = centre.back();
    at_to.outward = -geom::tangentAt(centre, geom::cumulativeLengths(centre), geom::length(centre));
    at_from.profile = at_to.profile = &road.profile;
  }
  // 3. Junctions.
  for (std::size_t n = 0; n < nodes_.size(); ++n) {
    if (arms[n].size() >= 2) {
      buildJunction(static_cast<int>(n), arms[n], arm_lanes[n], out, next_lane_id, next_marking_id);
    }
  }
}

void NetworkBuilder::buildJunction(int /*node*/, const std::vector<Arm>& arms,
                                   const std::vector<ArmLanes>& lanes, GeneratedNetwork& out,
                                   std::uint64_t& next_lane_id, std::uint64_t& next_marking_id) const {
  const std::size_t n_arms = arms.size();
  auto& all = out.map.lanes;
  // 3a. Lane connectors: straight keeps the lane, right turns from the rightmost lane into the
  //     rightmost lane, left turns from the leftmost into the leftmost (right-hand traffic).
  for (std::size_t a = 0; a < n_arms; ++a) {
    for (std::size_t b = 0; b < n_arms; ++b) {
      if (a == b || lanes[a].incoming.empty() || lanes[b].outgoing.empty()) continue;
      const double turn = signedTurn(-lanes[a].outward, lanes[b].outward);
      if (std::abs(turn) > kTurnMaxRad) continue;
      const auto& in = lanes[a].incoming;
      const auto& outl = lanes[b].outgoing;
      std::vector<std::pair<std::size_t, std::size_t>> moves;
      if (n_arms == 2 || std::abs(turn) < kStraightMaxTurnRad) {
        for (std::size_t i = 0; i < in.size(); ++i) {
          const std::size_t j = in.size() == 1 ? outl.size() - 1
              : static_cast<std::size_t>(std::lround(static_cast<double>(i * (outl.size() - 1)) /
                                                      static_cast<double>(in.size() - 1)));
          moves.emplace_back(in[i], outl[j]);
        }
      } else if (turn < 0.0) {
        moves.emplace_back(in.back(), outl.back());
      } else {
        moves.emplace_back(in.front(), outl.front());
      }
      for (const auto& [from, to] : moves) {
        const auto& fc = all[from].centre;
        const auto& tc = all[to].centre;
        const Vec2 d0 = (fc.back() - fc[fc.size() - 2]).normalized();
        const Vec2 d1 = (tc[1] - tc.front()).normalized();
        const double width = lanes[b].profile->lane_width_m;
        const double speed = std::min(lanes[a].profile->speed_limit_mps, lanes[b].profile->speed_limit_mps);
        const std::size_t c = addLane(out, next_lane_id,
                                      geom::bezierConnector(fc.back(), d0, tc.front(), d1, point_step_m_ / 2.0),
                                      width, speed);
        all[c].successors.push_back(all[to].id);
        all[from].successors.push_back(all[c].id);
      }
    }
  }
  // 3b. Edge lines around the kerb corners between neighbouring arms (ccw order).
  for (std::size_t a = 0; a < n_arms; ++a) {
    const std::size_t b = (a + 1) % n_arms;
    if (!lanes[a].profile->edge_lines || !lanes[b].profile->edge_lines) continue;
    const Vec2 pa = lanes[a].point + geom::leftNormal(lanes[a].outward) * halfWidth(*lanes[a].profile);
    const Vec2 pb = lanes[b].point - geom::leftNormal(lanes[b].outward) * halfWidth(*lanes[b].profile);
    addMarking(out, next_marking_id, core::MarkingType::Solid,
               geom::bezierConnector(pa, -lanes[a].outward, pb, lanes[b].outward, point_step_m_ / 2.0),
               lanes[a].profile->dashes);
  }
  // 3c. Stop lines across the incoming lanes: every arm of a 4-way junction, the stem of a T.
  if (n_arms < 3) return;
  std::vector<bool> has_stop(n_arms, n_arms >= 4);
  if (n_arms == 3) {
    std::size_t widest = 0;
    double widest_gap = -1.0;
    for (std::size_t a = 0; a < n_arms; ++a) {
      double gap = arms[(a + 1) % n_arms].angle - arms[a].angle;
      if (gap <= 0.0) gap += 2.0 * kPi;
      if (gap > widest_gap) { widest_gap = gap; widest = a; }
    }
    has_stop[(widest + 2) % n_arms] = true;  // the arm facing the missing one
    ++out.t_junctions;
  } else {
    ++out.four_way_junctions;
  }
  for (std::size_t a = 0; a < n_arms; ++a) {
    if (!has_stop[a] || lanes[a].incoming.empty()) continue;
    const RoadProfileConfig& p = *lanes[a].profile;
    const Vec2 base = lanes[a].point + lanes[a].outward * kStopLineSetbackM;
    const Vec2 side = geom::leftNormal(lanes[a].outward);  // incoming lanes lie on this side
    addMarking(out, next_marking_id, core::MarkingType::Solid,
               {base + side * (p.median_width_m / 2.0), base + side * halfWidth(p)}, p.dashes);
    ++out.stop_lines;
  }
}

}  // namespace lanegeo::sim
