#include "lanegeo/sim/gauss_markov.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace lanegeo::sim {

GaussMarkovProcess::GaussMarkovProcess(double sigma, double tau_s) : sigma_(sigma), tau_s_(tau_s) {
  if (!(sigma >= 0.0) || !std::isfinite(sigma)) {
    throw std::invalid_argument("GaussMarkovProcess: sigma must be finite and >= 0, got " +
                                std::to_string(sigma));
  }
  if (!(tau_s > 0.0) || !std::isfinite(tau_s)) {
    throw std::invalid_argument("GaussMarkovProcess: correlation time must be finite and > 0 s, got " +
                                std::to_string(tau_s));
  }
}

void GaussMarkovProcess::start(Rng& rng) { value_ = rng.normal(sigma_); }

double GaussMarkovProcess::step(double dt_s, Rng& rng) {
  const double phi = std::exp(-std::max(0.0, dt_s) / tau_s_);
  value_ = phi * value_ + std::sqrt(std::max(0.0, 1.0 - phi * phi)) * rng.normal(sigma_);
  return value_;
}

}  // namespace lanegeo::sim
