// Detection model on a hand-built map: visible range, dashes, spacing, noise and rates.
#include <gtest/gtest.h>

#include <cmath>

#include "lanegeo/sim/detection_model.hpp"

namespace lanegeo::sim {
namespace {

// A solid line at y = +1.75 and a dashed one (3 m / 6 m) at y = -1.75, x from -100 to 1000.
io::MapData twoLines() {
  io::MapData m;
  m.markings.push_back({11, core::MarkingType::Solid, {{-100.0, 1.75}, {1000.0, 1.75}}});
  m.markings.push_back({12, core::MarkingType::Dashed, {{-100.0, -1.75}, {450.0, -1.75}, {1000.0, -1.75}}});
  return m;
}

DetectionNoiseConfig noiseFree() {
  DetectionNoiseConfig c;
  c.point_noise_sigma_m = 0.0;
  c.marking_drop_probability = 0.0;
  c.occlusion_probability = 0.0;
  c.false_positives_max_per_frame = 0;
  c.empty_frame_probability = 0.0;
  return c;
}

TEST(Detections, SolidLineIsCutToTheVisibleBoxAndSampledEveryMetre) {
  const io::MapData map = twoLines();
  const DetectionSimulator sim(map, DashPatternTable{}, noiseFree(), 1);
  Rng rng(1, 0);
  const io::DetectionFrame f = sim.detect(5.0, {0.0, 0.0, 0.0}, rng);
  EXPECT_DOUBLE_EQ(f.stamp, 5.0);
  const core::DetectedMarking* solid = nullptr;
  for (const auto& m : f.markings) if (m.type == core::MarkingType::Solid) solid = &m;
  ASSERT_NE(solid, nullptr);
  ASSERT_EQ(solid->points.size(), 28U);  // x = 3, 4, ..., 30
  for (std::size_t k = 0; k < 28; ++k) {
    EXPECT_NEAR(solid->points[k].x(), 3.0 + static_cast<double>(k), 1e-9);
    EXPECT_NEAR(solid->points[k].y(), 1.75, 1e-9);
  }
}

TEST(Detections, DashedLineComesAsPhysicalDashes) {
  const io::MapData map = twoLines();
  const DetectionSimulator sim(map, DashPatternTable{}, noiseFree(), 2);
  const double phase = sim.dashPhase(1);
  ASSERT_GE(phase, 0.0);
  ASSERT_LT(phase, 9.0);
  for (double x0 : {0.0, 1.3, 4.7, 250.0, 449.0}) {  // 449: the map polyline has a vertex at 450
    const auto pieces = sim.visiblePieces({x0, 0.0, 0.0});
    double painted = 0.0;
    for (const auto& p : pieces) {
      if (p.marking_index != 1) continue;
      // Every piece lies on a dash [phase + 9k, phase + 9k + 3] and inside the box.
      const double k = std::floor((p.s_begin_m - phase + 1e-9) / 9.0);
      EXPECT_GE(p.s_begin_m, phase + 9.0 * k - 1e-9);
      EXPECT_LE(p.s_end_m, phase + 9.0 * k + 3.0 + 1e-9);
      EXPECT_GE(p.s_begin_m - 100.0, x0 + 3.0 - 1e-9);
      EXPECT_LE(p.s_end_m - 100.0, x0 + 30.0 + 1e-9);
      painted += p.s_end_m - p.s_begin_m;
    }
    EXPECT_NEAR(painted, 27.0 / 3.0, 3.0) << "x0 = " << x0;  // a third of 27 m, +- one dash
  }
}

TEST(Detections, LookingSidewaysSeesNothingOfLinesBehindTheBox) {
  const io::MapData map = twoLines();
  const DetectionSimulator sim(map, DashPatternTable{}, noiseFree(), 1);
  // Heading north from the origin: visible world y in [3, 30]; the lines are at +-1.75.
  EXPECT_TRUE(sim.visiblePieces({0.0, 0.0, 1.5707963267948966}).empty());
  // Standing at y = -20 heading north: both lines are crossed at x_vehicle = 18.25 / 21.75.
  const auto crossing = sim.visiblePieces({0.0, -20.0, 1.5707963267948966});
  ASSERT_FALSE(crossing.empty());
  EXPECT_EQ(crossing.front().marking_index, 0U);
  EXPECT_NEAR(crossing.front().s_end_m - crossing.front().s_begin_m, 24.0, 1e-9);  // |y| <= 12
}

TEST(Detections, PointNoiseHasTheConfiguredSigma) {
  DetectionNoiseConfig c = noiseFree();
  c.point_noise_sigma_m = 0.05;
  const io::MapData map = twoLines();
  const DetectionSimulator sim(map, DashPatternTable{}, c, 1);
  Rng rng(2, 0);
  double sum2 = 0.0;
  std::size_t n = 0;
  for (int f = 0; f < 500; ++f) {
    for (const auto& m : sim.detect(0.0, {static_cast<double>(f), 0.0, 0.0}, rng).markings) {
      for (const auto& p : m.points) {
        sum2 += std::pow(std::abs(p.y()) - 1.75, 2);
        ++n;
      }
    }
  }
  ASSERT_GT(n, 10000U);
  EXPECT_NEAR(std::sqrt(sum2 / static_cast<double>(n)), 0.05, 0.0015);
}

TEST(Detections, DropEmptyAndFalsePositiveRates) {
  const io::MapData map = twoLines();
  DetectionNoiseConfig c = noiseFree();
  c.marking_drop_probability = 0.15;
  c.empty_frame_probability = 0.05;
  c.false_positives_max_per_frame = 2;
  const DetectionSimulator sim(map, DashPatternTable{}, c, 1);
  Rng rng(3, 0);
  const int frames = 20000;
  int empty = 0, solid_seen = 0, false_count = 0, max_false = 0;
  for (int f = 0; f < frames; ++f) {
    const auto frame = sim.detect(0.0, {0.0, 0.0, 0.0}, rng);
    if (frame.markings.empty()) { ++empty; continue; }
    int false_here = 0;
    bool solid = false;
    for (const auto& m : frame.markings) {
      const bool on_solid = std::all_of(m.points.begin(), m.points.end(), [](const auto& p) { return std::abs(p.y() - 1.75) < 1e-9; });
      const bool on_dashed = std::all_of(m.points.begin(), m.points.end(), [](const auto& p) { return std::abs(p.y() + 1.75) < 1e-9; });
      solid = solid || on_solid;
      if (!on_solid && !on_dashed) ++false_here;
      for (const auto& p : m.points) {  // all inside the visible box (no point noise here)
        EXPECT_GE(p.x(), 3.0 - 1e-9);
        EXPECT_LE(p.x(), 30.0 + 1e-9);
        EXPECT_LE(std::abs(p.y()), 12.0 + 1e-9);
      }
    }
    solid_seen += solid ? 1 : 0;
    false_count += false_here;
    max_false = std::max(max_false, false_here);
  }
  const double non_empty = frames - empty;
  EXPECT_NEAR(empty / static_cast<double>(frames), 0.05, 0.005);          // sd 0.0015
  EXPECT_NEAR(1.0 - solid_seen / non_empty, 0.15, 0.01);                   // sd 0.0026
  EXPECT_NEAR(false_count / non_empty, 1.0, 0.03);                         // uniform {0, 1, 2}
  EXPECT_EQ(max_false, 2);
}

TEST(Detections, ParallelFalsePositivesSitHalfToOneAndAHalfMetresBeside) {
  io::MapData map;
  map.markings.push_back({1, core::MarkingType::Solid, {{-100.0, 0.0}, {1000.0, 0.0}}});
  DetectionNoiseConfig c = noiseFree();
  c.false_positives_min_per_frame = 1;
  c.false_positives_max_per_frame = 1;
  c.false_positive_parallel_fraction = 1.0;
  const DetectionSimulator sim(map, DashPatternTable{}, c, 1);
  Rng rng(4, 0);
  for (int f = 0; f < 500; ++f) {
    const auto frame = sim.detect(0.0, {0.0, 0.0, 0.0}, rng);
    ASSERT_EQ(frame.markings.size(), 2U);
    for (const auto& m : frame.markings) {
      const double y = std::abs(m.points.front().y());
      if (y < 1e-9) continue;  // the real line
      EXPECT_GE(y, 0.5 - 1e-9);
      EXPECT_LE(y, 1.5 + 1e-9);
      for (const auto& p : m.points) EXPECT_NEAR(std::abs(p.y()), y, 1e-9);  // parallel
    }
  }
}

TEST(Detections, OcclusionCutsAGapOutOfTheLine) {
  io::MapData map;
  map.markings.push_back({1, core::MarkingType::Solid, {{-100.0, 0.0}, {1000.0, 0.0}}});
  DetectionNoiseConfig c = noiseFree();
  c.occlusion_probability = 1.0;
  c.occlusion_min_length_m = 6.0;
  c.occlusion_max_length_m = 6.0;
  const DetectionSimulator sim(map, DashPatternTable{}, c, 1);
  Rng rng(5, 0);
  int split = 0;
  for (int f = 0; f < 300; ++f) {
    double visible = 0.0;
    const auto frame = sim.detect(0.0, {0.0, 0.0, 0.0}, rng);
    for (const auto& m : frame.markings) visible += m.points.back().x() - m.points.front().x();
    EXPECT_LE(visible, 27.0 - 3.0 + 1e-9);  // the gap centre is inside, so >= 3 m are hidden
    EXPECT_GE(visible, 27.0 - 6.0 - 0.5 - 1e-9);  // a remnant < min_piece_length_m is not reported
    split += frame.markings.size() == 2 ? 1 : 0;
  }
  EXPECT_GT(split, 150);  // gap fully inside for centres in [6, 27] of [3, 30]: ~78 %
}

TEST(Detections, InvalidConfigIsRejected) {
  DetectionNoiseConfig c;
  c.marking_drop_probability = 1.5;
  const io::MapData map = twoLines();
  EXPECT_THROW(DetectionSimulator(map, DashPatternTable{}, c, 1), std::invalid_argument);
}

}  // namespace
}  // namespace lanegeo::sim
