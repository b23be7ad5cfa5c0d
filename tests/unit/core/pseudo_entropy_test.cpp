#include "lanegeo/core/pseudo_entropy.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "lanegeo/core/search_area.hpp"

namespace lanegeo::core {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(PseudoEntropy, Eq7OnASignal) {
  // -(0.5 log 1.5 + 0 + 1 log 2) by hand.
  EXPECT_NEAR(pseudoEntropyOfDeltas({0.5, 0.0, 1.0}), -(0.5 * std::log(1.5) + std::log(2.0)), 1e-12);
  EXPECT_DOUBLE_EQ(pseudoEntropyOfDeltas({}), 0.0);
}

TEST(PseudoEntropy, StraightLineIsZero) {
  PseudoEntropyConfig cfg;
  EXPECT_NEAR(pseudoEntropy({{{0, 0}, {30, 0}}, {{0, 3.5}, {30, 3.5}}}, cfg, 500), 0.0, 1e-12);
}

TEST(PseudoEntropy, KnownStaircaseWithStepNormalisation) {
  // Resampled at 3 m the staircase keeps its vertices; two turns of |π/2|:
  // S = -(2 · π/2 · log(1 + π/2)) / 3 (step normalisation, 1/m).
  PseudoEntropyConfig cfg;
  cfg.entropy_step_m = 3.0;
  const double expected = -(2.0 * (kPi / 2) * std::log(1.0 + kPi / 2)) / 3.0;
  EXPECT_NEAR(pseudoEntropy({{{0, 0}, {3, 0}, {3, 3}, {6, 3}}}, cfg, 500), expected, 1e-12);
  EXPECT_NEAR(expected, -0.98879, 1e-4);  // the number itself, computed by hand
}

TEST(PseudoEntropy, SmoothArcIsStepIndependent) {
  // Quarter arc, r = 20 m (L = 31.4 m): S ≈ -Θ²/L = -0.0785 /m at any step much smaller than r.
  Polyline2 arc;
  for (int k = 0; k <= 400; ++k) {
    const double a = (kPi / 2) * k / 400.0;
    arc.emplace_back(20.0 * std::cos(a), 20.0 * std::sin(a));
  }
  PseudoEntropyConfig a, b;
  a.entropy_step_m = 1.0;
  b.entropy_step_m = 2.0;
  const double sa = pseudoEntropy({arc}, a, 1000), sb = pseudoEntropy({arc}, b, 1000);
  EXPECT_NEAR(sa, -(kPi / 2) * (kPi / 2) / (20.0 * kPi / 2), 0.01);
  EXPECT_NEAR(sa, sb, 0.01);
}

TEST(SelfTuning, Eq8AtHandPickedEntropies) {
  const SearchArea phi{5.0, 4.0, 0.2};
  const double s_min = -0.3;
  const SearchArea zero = selfTunedSearchArea(phi, 0.0, s_min);
  EXPECT_DOUBLE_EQ(zero.x_m, 0.0);
  EXPECT_DOUBLE_EQ(zero.yaw_rad, 0.0);
  EXPECT_TRUE(zero.isZero());
  const SearchArea half = selfTunedSearchArea(phi, s_min / 2, s_min);
  EXPECT_DOUBLE_EQ(half.x_m, 2.5);
  EXPECT_DOUBLE_EQ(half.y_m, 2.0);
  EXPECT_DOUBLE_EQ(half.yaw_rad, 0.1);
  for (const double s : {s_min, 2 * s_min, -100.0}) {
    const SearchArea full = selfTunedSearchArea(phi, s, s_min);
    EXPECT_DOUBLE_EQ(full.x_m, 5.0);
    EXPECT_DOUBLE_EQ(full.y_m, 4.0);
    EXPECT_DOUBLE_EQ(full.yaw_rad, 0.2);
  }
}

TEST(SelfTuning, DegenerateInputsFallBackToNn) {
  EXPECT_DOUBLE_EQ(selfTuningFactor(NAN, -0.3), 0.0);
  EXPECT_DOUBLE_EQ(selfTuningFactor(-0.1, 0.0), 0.0);   // S_min must be < 0
  EXPECT_DOUBLE_EQ(selfTuningFactor(0.2, -0.3), 0.0);   // S > 0 cannot come from Eq. 7
}

}  // namespace
}  // namespace lanegeo::core
