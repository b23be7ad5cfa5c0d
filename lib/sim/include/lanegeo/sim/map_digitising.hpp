// The error of a map digitised by hand from aerial imagery ("every dash its own marking,
// ends digitised with about 0.1 m noise", issue 10), seeded (RngStream::MapDigitising).
// A short marking (a dash, a short piece of line: at most max_redrawn_length_m long) is
// redrawn through the vertices an annotator clicks (its ends, and where it bends: the true
// polyline simplified to within tolerance_m, greedily from its start), each placed with Gaussian
// noise of σ per coordinate: a straight dash is its two clicked ends, so the whole dash is
// off by about σ. A longer marking keeps its drawn interior; its two ends are clicked anew.
// (Until 2026-12-22 every marking kept its interior, so a generated dash of 3-5 points was
// exact but for its tips: the generated aerial maps were nearly exact across their dashes,
// kinder than the 2-point dashes of the Karlsruhe aerial drive, README.md.)
#pragma once

#include <cstdint>

#include "lanegeo/io/map_data.hpp"

namespace lanegeo::sim {

struct DigitisingConfig {
  double sigma_m = 0.1;         // noise of each clicked vertex, per coordinate (m)
  double tolerance_m = 0.05;    // a redrawn marking stays this close to the true one (m)
  double max_redrawn_length_m = 15.0;  // longer markings keep their interior (m)
};

/// `map` digitised as above (markings of >= 2 points; the vertices clicked are moved by
/// N(0, σ²) in x and y). σ = 0 returns the map unchanged. Throws std::invalid_argument for
/// σ, tolerance or redrawn length < 0 or not finite.
io::MapData withHandDigitisedMarkings(io::MapData map, const DigitisingConfig& config, std::uint64_t seed);

}  // namespace lanegeo::sim
