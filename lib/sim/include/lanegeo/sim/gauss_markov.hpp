// First-order Gauss-Markov process: the odometry's slowly wandering bias.
//   b(t + dt) = phi * b(t) + sqrt(1 - phi^2) * sigma * w,   phi = exp(-dt / tau),  w ~ N(0, 1)
// Exact discretisation of db/dt = -b / tau + noise: stationary standard deviation sigma and
// autocorrelation E[b(t) b(t + dt)] = sigma^2 exp(-|dt| / tau) for any step dt.
#pragma once

#include "lanegeo/sim/rng.hpp"

namespace lanegeo::sim {

class GaussMarkovProcess {
 public:
  /// sigma: stationary standard deviation (any unit); tau_s: correlation time (s, > 0).
  /// Throws std::invalid_argument for sigma < 0 or tau_s <= 0.
  GaussMarkovProcess(double sigma, double tau_s);

  /// Draws the initial value from the stationary distribution N(0, sigma^2).
  void start(Rng& rng);
  /// Advances by dt_s >= 0 seconds and returns the new value.
  double step(double dt_s, Rng& rng);
  double value() const { return value_; }

 private:
  double sigma_;
  double tau_s_;
  double value_ = 0.0;
};

}  // namespace lanegeo::sim
