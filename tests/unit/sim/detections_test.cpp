// Detection model on a hand-built map: visible range, dashes, spacing, noise and rates.
#include <gtest/gtest.h>

#include <cmath>

#include "detection_test_maps.hpp"
#include "lanegeo/sim/detection_model.hpp"

namespace lanegeo::sim {
namespace {

using test_maps::noiseFree;
using test_maps::twoLines;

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

// Map for the painted-dash tests: solid 11, Dashed 12 (1100 m, 3 m / 6 m, vertex at s = 550),
// Dashed 50 (20 m, 6 m / 12 m: clipped at both ends), one lane. Largest id 50.
io::MapData mapForPainting(DashPatternTable& dashes) {
  io::MapData m = twoLines();
  m.markings.push_back({50, core::MarkingType::Dashed, {{0.0, 5.0}, {20.0, 5.0}}});
  io::Lane lane;
  lane.id = 900;
  lane.centre = {{-100.0, 0.0}, {1000.0, 0.0}};
  lane.successors = {901};
  m.lanes.push_back(lane);
  dashes.by_marking_id[50] = DashPattern{6.0, 12.0};
  return m;
}

struct Interval {
  double s0, s1;
};

TEST(PaintedDashMap, EveryDashedMarkingBecomesItsDashesWithNewIds) {
  DashPatternTable dashes;
  const io::MapData map = mapForPainting(dashes);
  const DetectionSimulator sim(map, dashes, noiseFree(), 3);
  const double p = sim.dashPhase(1), q = sim.dashPhase(2);  // in [0, 9), [0, 18)
  // Marking 12 (L = 1100, min piece 0.5): a leading remnant [0, p - 6] if p - 6 >= 0.5; full
  // dashes [p + 9k, p + 9k + 3] for k = 0 .. floor((1097 - p) / 9); a trailing remnant
  // [t, 1100] from t = p + 9 (k_max + 1) if 1100 - t >= 0.5.
  std::vector<Interval> want12;
  if (p - 6.0 >= 0.5) want12.push_back({0.0, p - 6.0});
  const int k_max = static_cast<int>(std::floor((1097.0 - p) / 9.0));
  for (int k = 0; k <= k_max; ++k) want12.push_back({p + 9.0 * k, p + 9.0 * k + 3.0});
  const double t = p + 9.0 * (k_max + 1);
  if (1100.0 - t >= 0.5) want12.push_back({t, 1100.0});
  // Marking 50 (L = 20, period 18): [0, q - 12] if q - 12 >= 0.5; [q, min(q + 6, 20)] always
  // (20 - q > 2); [q + 18, 20] if 20 - (q + 18) >= 0.5.
  std::vector<Interval> want50;
  if (q - 12.0 >= 0.5) want50.push_back({0.0, q - 12.0});
  want50.push_back({q, std::min(q + 6.0, 20.0)});
  if (2.0 - q >= 0.5) want50.push_back({q + 18.0, 20.0});

  const io::MapData painted = sim.mapWithPaintedDashes();
  ASSERT_EQ(painted.markings.size(), 1 + want12.size() + want50.size());
  // The solid line and the lane are unchanged.
  EXPECT_EQ(painted.markings[0].id, 11U);
  EXPECT_EQ(painted.markings[0].type, core::MarkingType::Solid);
  EXPECT_EQ(painted.markings[0].points, map.markings[0].points);
  ASSERT_EQ(painted.lanes.size(), 1U);
  EXPECT_EQ(painted.lanes[0].id, 900U);
  EXPECT_EQ(painted.lanes[0].centre, map.lanes[0].centre);
  EXPECT_EQ(painted.lanes[0].successors, map.lanes[0].successors);
  // Dashes in map order, ids 51, 52, ... (after the largest id 50), ends at the arc lengths.
  std::size_t i = 1;
  std::uint64_t id = 51;
  const auto check = [&](const std::vector<Interval>& want, double x_at_s0, double y) {
    for (const Interval& w : want) {
      const core::MapMarking& d = painted.markings[i++];
      EXPECT_EQ(d.id, id++);
      EXPECT_EQ(d.type, core::MarkingType::Dashed);
      ASSERT_GE(d.points.size(), 2U);
      EXPECT_NEAR(d.points.front().x(), x_at_s0 + w.s0, 1e-9);
      EXPECT_NEAR(d.points.back().x(), x_at_s0 + w.s1, 1e-9);
      for (const auto& pt : d.points) EXPECT_NEAR(pt.y(), y, 1e-12);
    }
  };
  check(want12, -100.0, -1.75);
  check(want50, 0.0, 5.0);
  // The dash across the vertex at s = 550 (x = 450) keeps the vertex.
  for (const auto& d : painted.markings) {
    if (d.points.size() == 3) {
      EXPECT_NEAR(d.points[1].x(), 450.0, 1e-12);
    }
  }
}

TEST(PaintedDashMap, DashedMarkingsWithNothingToCutAreKeptWhole) {
  // A zero pattern (no period) and a marking of zero length cannot be cut into dashes.
  DashPatternTable dashes;
  io::MapData map;
  map.markings.push_back({7, core::MarkingType::Dashed, {{0.0, 0.0}, {30.0, 0.0}}});
  map.markings.push_back({8, core::MarkingType::Dashed, {{5.0, 3.0}, {5.0, 3.0}}});
  dashes.by_marking_id[7] = DashPattern{0.0, 0.0};
  const DetectionSimulator sim(map, dashes, noiseFree(), 5);
  const io::MapData painted = sim.mapWithPaintedDashes();
  ASSERT_EQ(painted.markings.size(), 2U);
  EXPECT_EQ(painted.markings[0].id, 7U);
  EXPECT_EQ(painted.markings[0].points, map.markings[0].points);
  EXPECT_EQ(painted.markings[1].id, 8U);
  EXPECT_EQ(painted.markings[1].points, map.markings[1].points);
}

TEST(PaintedDashMap, DashEndsCoincideWithTheDetectedDashes) {
  DashPatternTable dashes;
  const io::MapData map = mapForPainting(dashes);
  const DetectionSimulator sim(map, dashes, noiseFree(), 4);
  const io::MapData painted = sim.mapWithPaintedDashes();
  // World x of every painted dash end of marking 12 (y = -1.75) and 50 (y = 5).
  const auto hasDash = [&](double y, double x0, double x1) {
    for (const auto& d : painted.markings) {
      if (d.type == core::MarkingType::Dashed && std::abs(d.points.front().y() - y) < 1e-9 &&
          std::abs(d.points.front().x() - x0) < 1e-9 && std::abs(d.points.back().x() - x1) < 1e-9)
        return true;
    }
    return false;
  };
  std::size_t whole = 0;
  for (double x0 : {-3.0, 0.0, 4.2, 100.0, 440.0, 960.0}) {
    for (const VisiblePiece& v : sim.visiblePieces({x0, 0.0, 0.0})) {
      if (v.marking_index == 0) continue;
      // Box x in [x0 + 3, x0 + 30]; marking 12 starts at x = -100, 50 at x = 0.
      const double x_at_s0 = v.marking_index == 1 ? -100.0 : 0.0;
      const double y = v.marking_index == 1 ? -1.75 : 5.0;
      const double b = x_at_s0 + v.s_begin_m, e = x_at_s0 + v.s_end_m;
      const bool cut = b < x0 + 3.0 + 1e-6 || e > x0 + 30.0 - 1e-6;
      if (cut || e - b < 0.5) continue;  // view cut, or a remnant the map leaves out
      EXPECT_TRUE(hasDash(y, b, e)) << "marking " << v.marking_index << " [" << b << ", " << e << "]";
      ++whole;
    }
  }
  EXPECT_GE(whole, 12U);  // about 3 per 27 m box on marking 12, plus marking 50 from x0 = -3
}

TEST(Detections, InvalidConfigIsRejected) {
  DetectionNoiseConfig c;
  c.marking_drop_probability = 1.5;
  const io::MapData map = twoLines();
  EXPECT_THROW(DetectionSimulator(map, DashPatternTable{}, c, 1), std::invalid_argument);
}

}  // namespace
}  // namespace lanegeo::sim
