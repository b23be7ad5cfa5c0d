// The error of a map digitised by hand from aerial imagery: every marking's two end points
// (dash ends, line ends) placed with Gaussian noise of σ per coordinate, seeded
// (RngStream::MapDigitising). The interior points are exact.
#pragma once

#include <cstdint>

#include "lanegeo/io/map_data.hpp"

namespace lanegeo::sim {

/// `map` with the ends of every marking of >= 2 points moved by N(0, σ²) in x and y.
/// σ = 0 returns the map unchanged. Throws std::invalid_argument for σ < 0 or not finite.
io::MapData withDigitisedEnds(io::MapData map, double sigma_m, std::uint64_t seed);

}  // namespace lanegeo::sim
