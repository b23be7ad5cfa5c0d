// The simulator's random numbers: one seeded engine per independent stream.
// std::mt19937_64 is fully specified by the standard; the uniform and normal draws below are
// lib/core's portable distributions (lanegeo/core/random.hpp, instead of
// std::*_distribution, whose algorithms are implementation-defined) so that the same seed
// gives bit-identical drives on every standard library and compiler.
//
// Never two draws in one expression: C++ leaves the order in which a call's arguments are
// evaluated unspecified (gcc evaluates `Vec2(rng.normal(), rng.normal())` right to left,
// clang left to right), so such a line gives different drives per compiler. The pairs below
// are drawn in sequenced statements, y first: the order gcc gave the drives every figure was
// measured on.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>

namespace lanegeo::sim {

class Rng {
 public:
  /// `stream` separates independent uses of one drive seed (route, odometry, detections...),
  /// so that changing one noise setting does not reshuffle the others.
  Rng(std::uint64_t seed, std::uint64_t stream);

  /// Uniform in [0, 1).
  double uniform();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Standard normal (Box-Muller).
  double normal();
  /// Normal with mean 0 and standard deviation `sigma`.
  double normal(double sigma) { return sigma * normal(); }
  /// Uniform integer in [lo, hi] (inclusive).
  int integer(int lo, int hi);
  /// Uniform index in [0, n); n > 0.
  std::size_t index(std::size_t n);
  /// True with probability p.
  bool bernoulli(double p) { return uniform() < p; }
  /// (x, y) each normal with mean 0 and standard deviation `sigma`; y is drawn first.
  Eigen::Vector2d normal2(double sigma) {
    const double y = normal(sigma);
    const double x = normal(sigma);
    return {x, y};
  }
  /// x uniform in [x_lo, x_hi), y uniform in [y_lo, y_hi); y is drawn first.
  Eigen::Vector2d uniform2(double x_lo, double x_hi, double y_lo, double y_hi) {
    const double y = uniform(y_lo, y_hi);
    const double x = uniform(x_lo, x_hi);
    return {x, y};
  }

 private:
  std::mt19937_64 engine_;
};

/// Stream ids used by the drive simulator (documented so that tests can reproduce a stream).
enum class RngStream : std::uint64_t {
  Network = 1, Route = 2, Odometry = 3, Detections = 4, DashPhase = 5, Speed = 6,
  Envelope = 7,        // once-per-drive draws of the detector envelope
  MapDigitising = 8,   // noise of the map's digitised dash ends
};

inline Rng makeRng(std::uint64_t seed, RngStream stream) {
  return Rng(seed, static_cast<std::uint64_t>(stream));
}

}  // namespace lanegeo::sim
