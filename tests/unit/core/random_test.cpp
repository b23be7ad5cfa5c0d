// The portable engine and distributions of random.hpp: known outputs from the reference
// definitions, bounds, rough uniformity and normal moments.
#include "lanegeo/core/random.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace lanegeo::core {
namespace {

TEST(SplitMix64, PublishedVectorForSeed1234567) {
  // The widely published first outputs of SplitMix64 from state 1234567.
  std::uint64_t s = 1234567;
  const std::array<std::uint64_t, 5> expected = {6457827717110365317ULL, 3203168211198807973ULL,
                                                 9817491932198370423ULL, 4593380528125082431ULL,
                                                 16408922859458223821ULL};
  for (const std::uint64_t e : expected) EXPECT_EQ(splitMix64(s), e);
}

TEST(Xoshiro256ss, KnownOutputsFromReferenceDefinition) {
  // Computed with an independent big-integer transcription of the reference definitions
  // (state = four SplitMix64 outputs of the seed, then the xoshiro256** step).
  Xoshiro256ss a(1);
  for (const std::uint64_t e : {12966619160104079557ULL, 9600361134598540522ULL,
                                10590380919521690900ULL, 7218738570589545383ULL})
    EXPECT_EQ(a(), e);
  Xoshiro256ss b(42);
  for (const std::uint64_t e : {1546998764402558742ULL, 6990951692964543102ULL,
                                12544586762248559009ULL, 17057574109182124193ULL})
    EXPECT_EQ(b(), e);
}

TEST(Xoshiro256ss, ReseedRestartsTheStream) {
  Xoshiro256ss a(9);
  std::vector<std::uint64_t> first;
  for (int i = 0; i < 8; ++i) first.push_back(a());
  a.seed(9);
  for (const std::uint64_t v : first) EXPECT_EQ(a(), v);
  Xoshiro256ss c(10);
  EXPECT_NE(c(), first[0]);
}

TEST(Distributions, UniformUnitIsTheTop53Bits) {
  Xoshiro256ss e(42);
  // First output 1546998764402558742 >> 11 = 755370490430936, times 2^-53.
  EXPECT_DOUBLE_EQ(uniformUnit(e), 755370490430936.0 / 9007199254740992.0);
  EXPECT_NEAR(755370490430936.0 / 9007199254740992.0, 0.08386297105988216, 1e-16);
}

/// An engine that plays back a script: checks the rejection rule exactly.
struct ScriptedEngine {
  using result_type = std::uint64_t;
  std::vector<std::uint64_t> values;
  std::size_t next = 0;
  result_type operator()() { return values[next++ % values.size()]; }
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }
};

TEST(Distributions, UniformIndexRejectsTheIncompleteTopBlock) {
  const std::uint64_t max = ~std::uint64_t{0};
  // n = 3: 2^64 - 1 is divisible by 3, so the limit is 2^64 - 1 itself and only the value
  // 2^64 - 1 is rejected; 10 mod 3 = 1.
  ScriptedEngine e{{max, 10}};
  EXPECT_EQ(uniformIndex(e, 3), 1U);
  EXPECT_EQ(e.next, 2U);
  // n = 2^63 + 1: limit = 2^63 + 1 (one full block), so 2^63 + 1 and above are rejected.
  const std::uint64_t n = (std::uint64_t{1} << 63U) + 1U;
  ScriptedEngine f{{n, max, n - 1}};
  EXPECT_EQ(uniformIndex(f, static_cast<std::size_t>(n)), static_cast<std::size_t>(n - 1));
  EXPECT_EQ(f.next, 3U);
  ScriptedEngine g{{5}};
  EXPECT_EQ(uniformIndex(g, 0), 0U);
  EXPECT_EQ(uniformIndex(g, 1), 0U);
  EXPECT_EQ(g.next, 0U);  // nothing drawn
}

TEST(Distributions, UniformIndexBoundsAndRoughUniformity) {
  Xoshiro256ss e(7);
  constexpr std::size_t kBins = 7;
  constexpr int kDraws = 70000;
  std::array<int, kBins> count{};
  for (int i = 0; i < kDraws; ++i) {
    const std::size_t k = uniformIndex(e, kBins);
    ASSERT_LT(k, kBins);
    ++count[k];
  }
  // Chi-square with 6 degrees of freedom: 22.46 is its 0.999 quantile.
  double chi2 = 0.0;
  const double expected = kDraws / static_cast<double>(kBins);
  for (const int c : count) chi2 += (c - expected) * (c - expected) / expected;
  EXPECT_LT(chi2, 22.46);
}

TEST(Distributions, UniformRealBoundsAndMoments) {
  Xoshiro256ss e(3);
  constexpr int kDraws = 100000;
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < kDraws; ++i) {
    const double u = uniformReal(e, -2.0, 6.0);
    ASSERT_GE(u, -2.0);
    ASSERT_LT(u, 6.0);
    sum += u;
    sum2 += u * u;
  }
  const double mean = sum / kDraws, var = sum2 / kDraws - mean * mean;
  // U(-2, 6): mean 2, variance 64/12 = 5.33; standard error of the mean 0.0073.
  EXPECT_NEAR(mean, 2.0, 0.04);
  EXPECT_NEAR(var, 64.0 / 12.0, 0.1);
}

TEST(Distributions, StandardNormalMoments) {
  Xoshiro256ss e(11);
  constexpr int kDraws = 100000;
  double sum = 0.0, sum2 = 0.0;
  int beyond_2sigma = 0;
  for (int i = 0; i < kDraws; ++i) {
    const double z = standardNormal(e);
    ASSERT_TRUE(std::isfinite(z));
    sum += z;
    sum2 += z * z;
    if (std::abs(z) > 2.0) ++beyond_2sigma;
  }
  EXPECT_NEAR(sum / kDraws, 0.0, 0.02);
  EXPECT_NEAR(sum2 / kDraws, 1.0, 0.03);
  EXPECT_NEAR(beyond_2sigma / static_cast<double>(kDraws), 0.0455, 0.004);  // 2(1 - Φ(2))
}

}  // namespace
}  // namespace lanegeo::core
