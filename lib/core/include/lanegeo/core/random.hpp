// Portable seeded random numbers: the engine and the distribution functions are written out
// here, so that one seed gives the same stream with every compiler and standard library
// (std::*_distribution algorithms are implementation-defined; style rule 8).
//
// Engine: xoshiro256** 1.0 (Blackman & Vigna, "Scrambled Linear Pseudorandom Number
// Generators", 2018/2021), 256 bits of state, seeded by four outputs of SplitMix64 (Steele,
// Lea & Flood, "Fast Splittable Pseudorandom Number Generators", OOPSLA 2014), as its authors
// recommend. Reference definitions:
//   SplitMix64:  s += 0x9E3779B97F4A7C15;  z = s;
//                z = (z ^ (z >> 30)) · 0xBF58476D1CE4E5B9;  z = (z ^ (z >> 27)) · 0x94D049BB133111EB;
//                output z ^ (z >> 31).
//   xoshiro256**: output rotl(s1 · 5, 7) · 9;  t = s1 << 17;  s2 ^= s0;  s3 ^= s1;
//                s1 ^= s2;  s0 ^= s3;  s2 ^= t;  s3 = rotl(s3, 45).
//
// Distributions (templates over any engine returning 64 uniform bits per call, so that the
// simulator's std::mt19937_64 streams use the very same functions):
//   uniformUnit:  the top 53 bits as k · 2⁻⁵³ ∈ [0, 1);
//   uniformIndex: rejection sampling, r < ⌊(2⁶⁴-1)/n⌋·n accepted, r mod n: no modulo bias;
//   standardNormal: Box-Muller, √(-2 ln(1 - u₁)) cos(2π u₂).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace lanegeo::core {

/// One SplitMix64 step: advances `state` and returns the next output.
inline std::uint64_t splitMix64(std::uint64_t& state) {
  state += 0x9E3779B97F4A7C15ULL;
  std::uint64_t z = state;
  z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31U);
}

/// xoshiro256**: a UniformRandomBitGenerator (64-bit outputs) with a 64-bit seed.
class Xoshiro256ss {
 public:
  using result_type = std::uint64_t;

  explicit Xoshiro256ss(std::uint64_t seed_value = 1) { seed(seed_value); }

  /// State = four consecutive SplitMix64 outputs from `seed_value` (never all zero: SplitMix64
  /// is a bijection of its state, and four consecutive outputs cannot all be 0).
  void seed(std::uint64_t seed_value) {
    std::uint64_t sm = seed_value;
    for (std::uint64_t& w : s_) w = splitMix64(sm);
  }

  result_type operator()() {
    const std::uint64_t result = rotl(s_[1] * 5U, 7) * 9U;
    const std::uint64_t t = s_[1] << 17U;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) {
    return (x << static_cast<unsigned>(k)) | (x >> static_cast<unsigned>(64 - k));
  }
  std::array<std::uint64_t, 4> s_{};
};

/// Uniform double in [0, 1) from the top 53 bits of one 64-bit output.
template <class Engine>
double uniformUnit(Engine& engine) {
  return static_cast<double>(static_cast<std::uint64_t>(engine()) >> 11U) * (1.0 / 9007199254740992.0);
}

/// Uniform double in [lo, hi).
template <class Engine>
double uniformReal(Engine& engine, double lo, double hi) {
  return lo + (hi - lo) * uniformUnit(engine);
}

/// Uniform index in [0, n), unbiased (rejection); 0 when n ≤ 1. Bounded: the rejection
/// probability is below 1/2 per draw, so 64 rejections in a row (probability < 2⁻⁶⁴) fall
/// back to the plain modulo.
template <class Engine>
std::size_t uniformIndex(Engine& engine, std::size_t n) {
  if (n <= 1) return 0;
  const auto range = static_cast<std::uint64_t>(n);
  const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % range);
  for (int attempt = 0; attempt < 64; ++attempt) {
    const auto r = static_cast<std::uint64_t>(engine());
    if (r < limit) return static_cast<std::size_t>(r % range);
  }
  return static_cast<std::size_t>(static_cast<std::uint64_t>(engine()) % range);
}

/// Standard normal draw (Box-Muller, two uniforms per draw, the sine half discarded).
template <class Engine>
double standardNormal(Engine& engine) {
  constexpr double kTwoPi = 6.28318530717958647692;
  const double u1 = 1.0 - uniformUnit(engine);  // (0, 1]: the log is finite
  const double u2 = uniformUnit(engine);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

}  // namespace lanegeo::core
