// The named scenarios without a style or noise suffix give the very drives they gave before
// the envelope features existed: an FNV-1a hash over every double of the map, ground truth,
// prior and detections, computed on the simulator of commit 48b8212 (Debian 12, glibc
// libm). A change here means the default drives changed: every figure measured on them
// (README, the regression tests) would have to be measured again.
#include <gtest/gtest.h>

#include <cstdint>

#include "lanegeo/sim/rng.hpp"
#include "lanegeo/sim/scenarios.hpp"

namespace lanegeo::sim {
namespace {

struct Fnv1a {
  std::uint64_t h = 1469598103934665603ULL;
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) {
      h ^= c[i];
      h *= 1099511628211ULL;
    }
  }
  void add(double v) { bytes(&v, sizeof v); }
  void add(std::uint64_t v) { bytes(&v, sizeof v); }
};

std::uint64_t driveHash(const SimulatedDrive& d) {
  Fnv1a h;
  for (const auto& m : d.map.markings) {
    h.add(m.id);
    h.add(static_cast<std::uint64_t>(m.type));
    for (const auto& p : m.points) { h.add(p.x()); h.add(p.y()); }
  }
  for (const auto* t : {&d.groundtruth, &d.odometry})
    for (const auto& p : *t) { h.add(p.stamp); h.add(p.pose.x); h.add(p.pose.y); h.add(p.pose.yaw); }
  for (const auto& f : d.detections) {
    h.add(f.stamp);
    for (const auto& m : f.markings) {
      h.add(static_cast<std::uint64_t>(m.type));
      h.add(static_cast<double>(m.confidence));
      for (const auto& p : m.points) { h.add(p.x()); h.add(p.y()); }
    }
  }
  return h.h;
}

struct Golden {
  const char* scenario;
  std::uint64_t seed;
  std::uint64_t hash;
  std::size_t frames;
};

TEST(GoldenDrives, DefaultScenariosAreBitIdenticalToBeforeTheEnvelope) {
  const Golden golden[] = {
      {"rural", 7, 0xdf68625773fa423bULL, 426},
      {"rural", 3, 0x296efd5fb9f3441bULL, 426},
      {"motorway", 7, 0xeb739b7827be2162ULL, 1695},
      {"urban", 7, 0x12164591839ad314ULL, 6179},
      {"town-rural", 7, 0x688ba483ddcc4cdeULL, 4878},
  };
  for (const Golden& g : golden) {
    const SimulatedDrive d = simulateScenario(g.scenario, g.seed);
    EXPECT_EQ(d.groundtruth.size(), g.frames) << g.scenario << " seed " << g.seed;
    EXPECT_EQ(driveHash(d), g.hash) << g.scenario << " seed " << g.seed;
  }
}

// The pairs of draws are sequenced, y first, whatever order the compiler evaluates a call's
// arguments in (gcc right to left, clang left to right): the drives above are gcc's.
TEST(GoldenDrives, PairsOfDrawsTakeYFirstOnEveryCompiler) {
  Rng pairs(11, 3);
  Rng single(11, 3);
  const Eigen::Vector2d n = pairs.normal2(0.5);
  const double ny = single.normal(0.5);
  const double nx = single.normal(0.5);
  EXPECT_EQ(n.x(), nx);
  EXPECT_EQ(n.y(), ny);
  const Eigen::Vector2d u = pairs.uniform2(-3.0, -1.0, 10.0, 20.0);
  const double uy = single.uniform(10.0, 20.0);
  const double ux = single.uniform(-3.0, -1.0);
  EXPECT_EQ(u.x(), ux);
  EXPECT_EQ(u.y(), uy);
  EXPECT_NE(n.x(), n.y());  // two draws, not one twice
}

}  // namespace
}  // namespace lanegeo::sim
