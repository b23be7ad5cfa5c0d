#include "network_layouts.hpp"

#include <algorithm>
#include <cmath>

namespace lanegeo::sim {
namespace {
using geom::Vec2;
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

core::Polyline2 straight(const Vec2& a, const Vec2& b, double step_m) {
  return geom::resample(core::Polyline2{a, b}, step_m);
}

// Curve radii that fit: each corner's tangent length may use at most 45 % of each adjacent leg.
std::vector<double> fittingRadii(const std::vector<Vec2>& corners, double r_min, double r_max, Rng& rng) {
  std::vector<double> radii;
  for (std::size_t k = 1; k + 1 < corners.size(); ++k) {
    const Vec2 a = corners[k] - corners[k - 1], b = corners[k + 1] - corners[k];
    const double turn = std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)));
    const double room = 0.45 * std::min(a.norm(), b.norm());
    const double wanted = rng.uniform(r_min, r_max);
    const double t = std::tan(turn / 2.0);
    radii.push_back(t > 1e-9 ? std::min(wanted, room / t) : wanted);
  }
  return radii;
}

// Corners of an open road: legs of [min, max] length, heading changes of +-[min, max] degrees.
std::vector<Vec2> wanderingCorners(const Vec2& start, double heading, double total_m, double leg_min,
                                   double leg_max, double turn_min_deg, double turn_max_deg, Rng& rng) {
  std::vector<Vec2> corners{start};
  double travelled = 0.0;
  double side = rng.bernoulli(0.5) ? 1.0 : -1.0;
  for (int leg = 0; leg < 1000 && travelled < total_m; ++leg) {
    const double len = std::min(rng.uniform(leg_min, leg_max), total_m - travelled + 1.0);
    corners.push_back(corners.back() + len * geom::unitFromAngle(heading));
    travelled += len;
    heading += side * rng.uniform(turn_min_deg, turn_max_deg) * kDegToRad;
    side = -side;  // alternate: the road meanders but keeps its general direction
  }
  return corners;
}
}  // namespace

TownLayout addTownGrid(const TownGridConfig& config, double point_step_m, Rng& rng,
                       NetworkBuilder& builder) {
  TownLayout layout;
  const auto nx = static_cast<std::size_t>(config.nodes_x), ny = static_cast<std::size_t>(config.nodes_y);
  layout.node_ids.assign(nx, std::vector<int>(ny, -1));
  for (std::size_t i = 0; i < nx; ++i) {
    for (std::size_t j = 0; j < ny; ++j) {
      layout.node_ids[i][j] = builder.addNode({static_cast<double>(i) * config.block_x_m,
                                               static_cast<double>(j) * config.block_y_m});
    }
  }
  // Streets as (node a, node b); degrees to keep every interior junction at >= 3 arms.
  struct Street { std::size_t ia, ja, ib, jb; };
  std::vector<Street> streets;
  for (std::size_t i = 0; i < nx; ++i) {
    for (std::size_t j = 0; j < ny; ++j) {
      if (i + 1 < nx) streets.push_back({i, j, i + 1, j});
      if (j + 1 < ny) streets.push_back({i, j, i, j + 1});
    }
  }
  std::vector<std::vector<int>> degree(nx, std::vector<int>(ny, 0));
  for (const Street& s : streets) { ++degree[s.ia][s.ja]; ++degree[s.ib][s.jb]; }
  std::vector<bool> keep(streets.size(), true);
  for (std::size_t k = 0; k < streets.size(); ++k) {
    const Street& s = streets[k];
    const bool removable = degree[s.ia][s.ja] >= 4 && degree[s.ib][s.jb] >= 4;
    if (removable && rng.bernoulli(config.removed_street_fraction)) {
      keep[k] = false;
      --degree[s.ia][s.ja];
      --degree[s.ib][s.jb];
    }
  }
  for (std::size_t k = 0; k < streets.size(); ++k) {
    if (!keep[k]) continue;
    const Street& s = streets[k];
    const int a = layout.node_ids[s.ia][s.ja], b = layout.node_ids[s.ib][s.jb];
    const Vec2 pa(static_cast<double>(s.ia) * config.block_x_m, static_cast<double>(s.ja) * config.block_y_m);
    const Vec2 pb(static_cast<double>(s.ib) * config.block_x_m, static_cast<double>(s.jb) * config.block_y_m);
    builder.addRoad(a, b, straight(pa, pb, point_step_m), config.road, RoadKind::Town);
  }
  return layout;
}

void addRuralLoop(const RuralRoadConfig& config, const TownGridConfig& town,
                  const TownLayout& layout, double point_step_m, Rng& rng, NetworkBuilder& builder) {
  const std::size_t ix = layout.node_ids.size() - 1;
  const std::size_t ny = layout.node_ids.front().size();
  const std::size_t j_out = ny / 3, j_back = std::max(j_out + 1, (2 * ny) / 3);
  const Vec2 a(static_cast<double>(ix) * town.block_x_m, static_cast<double>(j_out) * town.block_y_m);
  const Vec2 b(static_cast<double>(ix) * town.block_x_m, static_cast<double>(j_back) * town.block_y_m);
  // Out east, bend south-east, swing north around a far corner, come back west into b.
  const Vec2 c1 = a + Vec2(rng.uniform(config.min_straight_m, config.max_straight_m), 0.0);
  const double bend = rng.uniform(20.0, 40.0) * kDegToRad;
  const Vec2 c2 = c1 + rng.uniform(config.min_straight_m, config.max_straight_m) * geom::unitFromAngle(-bend);
  const Vec2 c4 = b + Vec2(rng.uniform(config.min_straight_m, config.max_straight_m), 0.0);
  const Vec2 c3_jitter = rng.uniform2(0.8, 1.2, -0.1, 0.1) * config.min_straight_m;  // y drawn first
  const Vec2 c3(std::max(c2.x(), c4.x()) + c3_jitter.x(), 0.5 * (c2.y() + c4.y()) + c3_jitter.y());
  const std::vector<Vec2> corners{a, c1, c2, c3, c4, b};
  const auto radii = fittingRadii(corners, config.min_curve_radius_m, config.max_curve_radius_m, rng);
  builder.addRoad(layout.node_ids[ix][j_out], layout.node_ids[ix][j_back],
                  geom::filletedPath(corners, radii, point_step_m), config.road, RoadKind::Rural);
}

void addStandaloneRural(const RuralRoadConfig& config, double point_step_m, Rng& rng,
                        NetworkBuilder& builder) {
  const auto corners = wanderingCorners({0.0, 0.0}, 0.0, config.standalone_length_m,
                                        config.min_straight_m, config.max_straight_m, 10.0, 35.0, rng);
  const auto radii = fittingRadii(corners, config.min_curve_radius_m, config.max_curve_radius_m, rng);
  const int a = builder.addNode(corners.front()), b = builder.addNode(corners.back());
  builder.addRoad(a, b, geom::filletedPath(corners, radii, point_step_m), config.road, RoadKind::Rural);
}

void addMotorway(const MotorwayConfig& config, double point_step_m, Rng& rng,
                 NetworkBuilder& builder) {
  const Vec2 start(config.offset_east_m, config.offset_north_m);
  const auto corners = wanderingCorners(start, 0.0, config.length_m, 0.25 * config.length_m,
                                        0.4 * config.length_m, 8.0, 20.0, rng);
  const auto radii = fittingRadii(corners, config.min_curve_radius_m, config.max_curve_radius_m, rng);
  const int a = builder.addNode(corners.front()), b = builder.addNode(corners.back());
  builder.addRoad(a, b, geom::filletedPath(corners, radii, point_step_m), config.road, RoadKind::Motorway);
}

}  // namespace lanegeo::sim
