#include "lanegeo/sim/map_digitising.hpp"

#include <cmath>
#include <stdexcept>

#include "lanegeo/sim/rng.hpp"

namespace lanegeo::sim {

io::MapData withDigitisedEnds(io::MapData map, double sigma_m, std::uint64_t seed) {
  if (!(sigma_m >= 0.0) || !std::isfinite(sigma_m))
    throw std::invalid_argument("map end noise sigma must be finite and >= 0");
  if (sigma_m == 0.0) return map;
  Rng rng = makeRng(seed, RngStream::MapDigitising);
  for (core::MapMarking& m : map.markings) {
    if (m.points.size() < 2) continue;
    for (Eigen::Vector2d* end : {&m.points.front(), &m.points.back()})
      *end += rng.normal2(sigma_m);
  }
  return map;
}

}  // namespace lanegeo::sim
