#include "lanegeo/sim/map_digitising.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "lanegeo/sim/rng.hpp"
#include "polyline_ops.hpp"

namespace lanegeo::sim {
namespace {

/// Whether every point strictly between `from` and `to` lies within `tolerance_m` of the
/// straight line from line[from] to line[to].
bool straightEnough(const core::Polyline2& line, std::size_t from, std::size_t to, double tolerance_m) {
  const Eigen::Vector2d a = line[from], ab = line[to] - a;
  const double len2 = ab.squaredNorm();
  for (std::size_t k = from + 1; k < to; ++k) {
    const double u = len2 > 0.0 ? std::clamp((line[k] - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    if ((a + u * ab - line[k]).norm() > tolerance_m) return false;
  }
  return true;
}

/// The vertices an annotator clicks along a short marking: from each click, the farthest
/// point that the straight line to it keeps the drawn points within tolerance_m (greedy;
/// the marking's points are few, the loops bounded by their count squared).
core::Polyline2 clickedVertices(const core::Polyline2& line, double tolerance_m) {
  core::Polyline2 out{line.front()};
  std::size_t at = 0;
  while (at + 1 < line.size()) {
    std::size_t next = at + 1;
    while (next + 1 < line.size() && straightEnough(line, at, next + 1, tolerance_m)) ++next;
    out.push_back(line[next]);
    at = next;
  }
  return out;
}

}  // namespace

io::MapData withHandDigitisedMarkings(io::MapData map, const DigitisingConfig& config, std::uint64_t seed) {
  if (!(config.sigma_m >= 0.0) || !std::isfinite(config.sigma_m))
    throw std::invalid_argument("map digitising sigma must be finite and >= 0");
  if (!(config.tolerance_m >= 0.0) || !std::isfinite(config.tolerance_m) || !(config.max_redrawn_length_m >= 0.0) ||
      !std::isfinite(config.max_redrawn_length_m))
    throw std::invalid_argument("map digitising tolerance and redrawn length must be finite and >= 0");
  if (config.sigma_m == 0.0) return map;
  Rng rng = makeRng(seed, RngStream::MapDigitising);
  for (core::MapMarking& m : map.markings) {
    if (m.points.size() < 2) continue;
    if (geom::length(m.points) > config.max_redrawn_length_m) {  // a long line: its two ends
      for (Eigen::Vector2d* end : {&m.points.front(), &m.points.back()}) *end += rng.normal2(config.sigma_m);
      continue;
    }
    m.points = clickedVertices(m.points, config.tolerance_m);
    for (Eigen::Vector2d& p : m.points) p += rng.normal2(config.sigma_m);
  }
  return map;
}

}  // namespace lanegeo::sim
