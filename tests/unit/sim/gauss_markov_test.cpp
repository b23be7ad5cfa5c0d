// Gauss-Markov bias and the simulator's random numbers: statistics over long seeded runs.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "lanegeo/sim/gauss_markov.hpp"
#include "lanegeo/sim/rng.hpp"

namespace lanegeo::sim {
namespace {

TEST(GaussMarkov, StationarySigmaAndAutocorrelationAtTau) {
  // sigma 2.5 m, tau 90 s, 10 Hz over 2e5 s (~2200 tau): the sample sigma is within ~2 % and
  // the lag-tau autocorrelation within ~0.03 of exp(-1) = 0.368 (standard errors).
  const double sigma = 2.5, tau = 90.0, dt = 0.1;
  const std::size_t n = 2000000, lag = 900;
  GaussMarkovProcess gm(sigma, tau);
  Rng rng(42, 0);
  gm.start(rng);
  std::vector<double> b(n);
  for (std::size_t i = 0; i < n; ++i) b[i] = gm.step(dt, rng);
  double mean = 0.0, var = 0.0, cov = 0.0;
  for (double v : b) mean += v;
  mean /= static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) var += (b[i] - mean) * (b[i] - mean);
  var /= static_cast<double>(n);
  for (std::size_t i = 0; i + lag < n; ++i) cov += (b[i] - mean) * (b[i + lag] - mean);
  cov /= static_cast<double>(n - lag);
  EXPECT_NEAR(std::sqrt(var), sigma, 0.06 * sigma);
  EXPECT_NEAR(cov / var, std::exp(-1.0), 0.07);
  EXPECT_NEAR(mean, 0.0, 0.3);
  // One step: the increment b(t+dt) - phi b(t) has sigma sqrt(1 - phi^2) sigma = 0.1177 m.
  const double phi = std::exp(-dt / tau);
  double inc = 0.0;
  for (std::size_t i = 1; i < n; ++i) inc += std::pow(b[i] - phi * b[i - 1], 2);
  EXPECT_NEAR(std::sqrt(inc / static_cast<double>(n - 1)), sigma * std::sqrt(1.0 - phi * phi), 0.002);
}

TEST(GaussMarkov, ZeroStepKeepsTheValueAndZeroSigmaStaysZero) {
  GaussMarkovProcess gm(1.0, 10.0);
  Rng rng(1, 0);
  gm.start(rng);
  const double v = gm.value();
  EXPECT_EQ(gm.step(0.0, rng), v);
  GaussMarkovProcess flat(0.0, 10.0);
  flat.start(rng);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(flat.step(0.1, rng), 0.0);
}

TEST(GaussMarkov, RejectsBadParameters) {
  EXPECT_THROW(GaussMarkovProcess(-1.0, 10.0), std::invalid_argument);
  EXPECT_THROW(GaussMarkovProcess(1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(GaussMarkovProcess(1.0, std::nan("")), std::invalid_argument);
}

TEST(Rng, MomentsAndStreams) {
  Rng rng(7, 1);
  const int n = 400000;
  double su = 0.0, sn = 0.0, sn2 = 0.0;
  std::vector<int> counts(5, 0);
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    su += u;
    const double z = rng.normal();
    sn += z;
    sn2 += z * z;
    ++counts[rng.index(5)];
  }
  EXPECT_NEAR(su / n, 0.5, 0.003);
  EXPECT_NEAR(sn / n, 0.0, 0.006);
  EXPECT_NEAR(sn2 / n, 1.0, 0.01);
  for (int c : counts) EXPECT_NEAR(c, n / 5, 1000);  // sd ~ 253
  Rng a(7, 1), b(7, 1), c(7, 2);
  const double first = a.uniform();
  EXPECT_EQ(first, b.uniform());
  EXPECT_NE(first, c.uniform());
  for (int i = 0; i < 1000; ++i) {
    const int k = a.integer(0, 2);
    EXPECT_TRUE(k >= 0 && k <= 2);
  }
}

}  // namespace
}  // namespace lanegeo::sim
