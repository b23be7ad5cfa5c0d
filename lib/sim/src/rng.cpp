#include "lanegeo/sim/rng.hpp"

#include "lanegeo/core/random.hpp"

namespace lanegeo::sim {
namespace {

// The SplitMix64 output for state z: spreads (seed, stream) over the whole 64-bit seed space.
std::uint64_t mix(std::uint64_t z) { return core::splitMix64(z); }

}  // namespace

Rng::Rng(std::uint64_t seed, std::uint64_t stream) : engine_(mix(mix(seed) ^ stream)) {}

// The distributions are lib/core's (random.hpp), the one implementation in the project, over
// this simulator's own std::mt19937_64 streams (a fully specified engine: the drives of a
// seed stay what they were).
double Rng::uniform() { return core::uniformUnit(engine_); }

double Rng::normal() { return core::standardNormal(engine_); }

std::size_t Rng::index(std::size_t n) { return core::uniformIndex(engine_, n); }

int Rng::integer(int lo, int hi) {
  if (hi <= lo) return lo;
  const auto span = static_cast<std::size_t>(static_cast<long long>(hi) - lo + 1);
  return lo + static_cast<int>(index(span));
}

}  // namespace lanegeo::sim
