#include "lanegeo/sim/rng.hpp"

#include <cmath>

namespace lanegeo::sim {
namespace {

// SplitMix64 finaliser: spreads (seed, stream) over the whole 64-bit seed space.
std::uint64_t mix(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31U);
}

}  // namespace

Rng::Rng(std::uint64_t seed, std::uint64_t stream) : engine_(mix(mix(seed) ^ stream)) {}

double Rng::uniform() {
  // 53 random mantissa bits -> [0, 1).
  return static_cast<double>(engine_() >> 11U) * (1.0 / 9007199254740992.0);
}

double Rng::normal() {
  constexpr double kTwoPi = 6.28318530717958647692;
  const double u1 = 1.0 - uniform();  // (0, 1]: log is finite
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

std::size_t Rng::index(std::size_t n) {
  if (n <= 1) return 0;
  // Rejection sampling: no modulo bias.
  const std::uint64_t range = static_cast<std::uint64_t>(n);
  const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % range);
  for (int attempt = 0; attempt < 64; ++attempt) {
    const std::uint64_t r = engine_();
    if (r < limit) return static_cast<std::size_t>(r % range);
  }
  return static_cast<std::size_t>(engine_() % range);  // probability < 2^-64: never in practice
}

int Rng::integer(int lo, int hi) {
  if (hi <= lo) return lo;
  const auto span = static_cast<std::size_t>(static_cast<long long>(hi) - lo + 1);
  return lo + static_cast<int>(index(span));
}

}  // namespace lanegeo::sim
