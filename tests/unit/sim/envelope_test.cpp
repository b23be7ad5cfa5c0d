// The detector envelope (noise_profiles.hpp): statistics of each noise feature over seeded
// runs on a hand-built map, the profiles' values, the map styles of the named scenarios.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "detection_test_maps.hpp"
#include "lanegeo/sim/detection_model.hpp"
#include "lanegeo/sim/map_digitising.hpp"
#include "lanegeo/sim/noise_profiles.hpp"
#include "lanegeo/sim/scenarios.hpp"

namespace lanegeo::sim {
namespace {

constexpr double kSolidY = 1.75;

using test_maps::noiseFree;
using test_maps::twoLines;

bool onLine(const core::DetectedMarking& m, double y) {
  return std::all_of(m.points.begin(), m.points.end(), [y](const auto& p) { return std::abs(p.y() - y) < 1e-9; });
}

/// Per frame: was the solid line reported? (Empty frames are not frames here.)
std::vector<bool> solidSeen(const DetectionNoiseConfig& c, int frames, std::uint64_t seed) {
  const io::MapData map = twoLines();
  const DetectionSimulator sim(map, DashPatternTable{}, c, seed);
  Rng rng(seed, 0);
  std::vector<bool> seen;
  for (int f = 0; f < frames; ++f) {
    const auto frame = sim.detect(0.1 * f, {0.0, 0.0, 0.0}, rng);
    seen.push_back(std::any_of(frame.markings.begin(), frame.markings.end(),
                               [](const auto& m) { return onLine(m, kSolidY); }));
  }
  return seen;
}

/// Share of missed frames and the mean length of a run of missed frames.
std::pair<double, double> missedShareAndRun(const std::vector<bool>& seen) {
  std::size_t missed = 0, runs = 0;
  for (std::size_t i = 0; i < seen.size(); ++i) {
    if (seen[i]) continue;
    ++missed;
    if (i == 0 || seen[i - 1]) ++runs;
  }
  return {static_cast<double>(missed) / static_cast<double>(seen.size()),
          static_cast<double>(missed) / static_cast<double>(runs)};
}

TEST(Envelope, PersistentDropoutsLastAboutFiveFramesAtTheSameShare) {
  DetectionNoiseConfig c = noiseFree();
  c.marking_drop_probability = 0.15;
  c.marking_drop_mean_run_frames = 5.0;
  // 20000 frames: ~600 runs, geometric with mean 5 (sd 4.5): standard error 0.18 frames.
  const auto [share, run] = missedShareAndRun(solidSeen(c, 20000, 1));
  EXPECT_NEAR(share, 0.15, 0.025);
  EXPECT_NEAR(run, 5.0, 0.6);
  // The default: independent per frame, runs of 1 / (1 − 0.15) = 1.18 frames.
  c.marking_drop_mean_run_frames = 1.0;
  const auto [share_iid, run_iid] = missedShareAndRun(solidSeen(c, 20000, 1));
  EXPECT_NEAR(share_iid, 0.15, 0.01);
  EXPECT_NEAR(run_iid, 1.0 / 0.85, 0.05);
  // Deterministic per seed.
  EXPECT_EQ(solidSeen(envelopeNoise().detections, 500, 9), solidSeen(envelopeNoise().detections, 500, 9));
}

TEST(Envelope, LabelErrorRates) {
  DetectionNoiseConfig c = noiseFree();
  c.label_unknown_probability = 0.05;
  c.label_wrong_probability = 0.02;
  const io::MapData map = twoLines();
  const DetectionSimulator sim(map, DashPatternTable{}, c, 4);
  Rng rng(4, 0);
  std::size_t total = 0, unknown = 0, wrong = 0;
  for (int f = 0; f < 20000; ++f) {
    for (const auto& m : sim.detect(0.0, {0.0, 0.0, 0.0}, rng).markings) {
      const core::MarkingType truth = onLine(m, kSolidY) ? core::MarkingType::Solid : core::MarkingType::Dashed;
      ++total;
      if (m.type == core::MarkingType::Unknown) ++unknown;
      else if (m.type != truth) ++wrong;
    }
  }
  ASSERT_GT(total, 50000U);  // the solid line and 3 dashes per frame
  // Standard errors 0.0008 and 0.0005.
  EXPECT_NEAR(static_cast<double>(unknown) / static_cast<double>(total), 0.05, 0.004);
  EXPECT_NEAR(static_cast<double>(wrong) / static_cast<double>(total), 0.02, 0.003);
}

TEST(Envelope, EmptyFrameShareIsDrawnPerDriveBetweenFiveAndTwelvePercent) {
  // The envelope's range, nothing else that could empty a frame (all markings missed at once).
  DetectionNoiseConfig c = noiseFree();
  c.empty_frame_probability = envelopeNoise().detections.empty_frame_probability;
  c.empty_frame_probability_max = envelopeNoise().detections.empty_frame_probability_max;
  const io::MapData map = twoLines();
  std::vector<double> drawn;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const DetectionSimulator sim(map, DashPatternTable{}, c, seed);
    const double p = sim.emptyFrameProbability();
    EXPECT_GE(p, 0.05);
    EXPECT_LE(p, 0.12);
    drawn.push_back(p);
    Rng rng(seed, 0);
    int empty = 0;
    for (int f = 0; f < 20000; ++f) empty += sim.detect(0.0, {0.0, 0.0, 0.0}, rng).markings.empty() ? 1 : 0;
    EXPECT_NEAR(empty / 20000.0, p, 0.007) << "seed " << seed;  // standard error <= 0.0023
  }
  EXPECT_GT(*std::max_element(drawn.begin(), drawn.end()) - *std::min_element(drawn.begin(), drawn.end()), 0.01);
  // The default model keeps its fixed probability.
  EXPECT_DOUBLE_EQ(DetectionSimulator(map, DashPatternTable{}, DetectionNoiseConfig{}, 1).emptyFrameProbability(), 0.05);
}

TEST(Envelope, OcclusionGapsBetweenTwoAndEightMetres) {
  DetectionNoiseConfig c = noiseFree();
  c.occlusion_probability = 1.0;
  c.occlusion_min_length_m = envelopeNoise().detections.occlusion_min_length_m;
  c.occlusion_max_length_m = envelopeNoise().detections.occlusion_max_length_m;
  c.min_piece_length_m = 0.0;
  const io::MapData map = twoLines();
  const DetectionSimulator sim(map, DashPatternTable{}, c, 5);
  Rng rng(5, 0);
  double shortest = 1e9, longest = 0.0;
  for (int f = 0; f < 3000; ++f) {
    std::vector<std::pair<double, double>> pieces;  // x range of the solid line's pieces
    for (const auto& m : sim.detect(0.0, {0.0, 0.0, 0.0}, rng).markings)
      if (onLine(m, kSolidY)) pieces.emplace_back(m.points.front().x(), m.points.back().x());
    if (pieces.size() != 2) continue;  // the gap ran over an end of the visible stretch
    std::sort(pieces.begin(), pieces.end());
    const double gap = pieces[1].first - pieces[0].second;
    shortest = std::min(shortest, gap);
    longest = std::max(longest, gap);
  }
  EXPECT_GE(shortest, 2.0 - 1e-9);
  EXPECT_LE(longest, 8.0 + 1e-9);
  EXPECT_LT(shortest, 2.5);
  EXPECT_GT(longest, 7.5);
}

TEST(Envelope, ADoubleLineIsReportedAsOneSolidLine) {
  io::MapData map;
  map.markings.push_back({1, core::MarkingType::Solid, {{-100.0, 1.75}, {1000.0, 1.75}}});
  map.markings.push_back({2, core::MarkingType::Dashed, {{-100.0, 1.95}, {1000.0, 1.95}}});
  map.markings.push_back({3, core::MarkingType::Solid, {{-100.0, -1.75}, {1000.0, -1.75}}});
  DetectionNoiseConfig c = noiseFree();
  Rng rng(6, 0);
  const DetectionSimulator apart(map, DashPatternTable{}, c, 6);
  EXPECT_GT(apart.detect(0.0, {0.0, 0.0, 0.0}, rng).markings.size(), 2U);  // solid + dashes + other
  c.double_line_merge_distance_m = envelopeNoise().detections.double_line_merge_distance_m;
  const DetectionSimulator merged(map, DashPatternTable{}, c, 6);
  // A solid + dashed double line: the dashes vanish into the solid line, reported Solid.
  for (int f = 0; f < 20; ++f) {
    int solid_lines = 0;
    for (const auto& m : merged.detect(0.0, {0.3 * f, 0.0, 0.0}, rng).markings) {
      EXPECT_FALSE(onLine(m, 1.95)) << "frame " << f;
      if (onLine(m, 1.75)) {
        EXPECT_EQ(m.type, core::MarkingType::Solid);
        ++solid_lines;
      }
    }
    EXPECT_EQ(solid_lines, 1);
  }
  // Two solid lines side by side: always one line midway.
  map.markings[1].type = core::MarkingType::Solid;
  const DetectionSimulator solid_pair(map, DashPatternTable{}, c, 6);
  const auto frame = solid_pair.detect(0.0, {0.0, 0.0, 0.0}, rng);
  ASSERT_EQ(frame.markings.size(), 2U);
  EXPECT_EQ(std::count_if(frame.markings.begin(), frame.markings.end(), [](const auto& m) { return onLine(m, 1.85); }), 1);
}

TEST(Envelope, ProfilesCarryTheIssuesFigures) {
  const NoiseConfig e = envelopeNoise();
  EXPECT_DOUBLE_EQ(e.detections.marking_drop_probability, 0.15);
  EXPECT_DOUBLE_EQ(e.detections.marking_drop_mean_run_frames, 5.0);
  EXPECT_EQ(e.detections.false_positives_min_per_frame, 0);
  EXPECT_EQ(e.detections.false_positives_max_per_frame, 2);
  EXPECT_DOUBLE_EQ(e.odometry.bias_translation_sigma_m, 2.5);
  EXPECT_DOUBLE_EQ(e.odometry.bias_translation_correlation_time_s, 90.0);
  EXPECT_DOUBLE_EQ(e.odometry.bias_heading_sigma_deg, 0.4);
  const NoiseConfig s = stressNoise();
  EXPECT_DOUBLE_EQ(s.odometry.bias_translation_sigma_m, 5.0);
  EXPECT_DOUBLE_EQ(s.odometry.bias_translation_correlation_time_s, 45.0);
  EXPECT_DOUBLE_EQ(s.odometry.bias_heading_sigma_deg, 1.0);
  EXPECT_DOUBLE_EQ(s.detections.label_unknown_probability, 0.05);
  EXPECT_DOUBLE_EQ(noiseProfile("default").detections.marking_drop_mean_run_frames, 1.0);
  EXPECT_THROW(noiseProfile("gentle"), std::invalid_argument);
}

TEST(Envelope, HandDigitisingRedrawsShortMarkingsThroughTheirNoisyClicks) {
  io::MapData map;
  // 2000 straight dashes of three points (as the generated maps draw them) ...
  for (int k = 0; k < 2000; ++k)
    map.markings.push_back({static_cast<std::uint64_t>(k + 1), core::MarkingType::Dashed,
                            {{0.0, 4.0 * k}, {1.5, 4.0 * k}, {3.0, 4.0 * k}}});
  // ... a straight solid line of 100 m at 1 m steps, and a 12 m arc of radius 20 m.
  core::Polyline2 straight, arc;
  for (int i = 0; i <= 100; ++i) straight.emplace_back(static_cast<double>(i), -10.0);
  for (int i = 0; i <= 12; ++i) arc.emplace_back(20.0 * std::cos(i / 20.0), -40.0 + 20.0 * std::sin(i / 20.0));
  map.markings.push_back({9001, core::MarkingType::Solid, straight});
  map.markings.push_back({9002, core::MarkingType::Solid, arc});
  const DigitisingConfig config;  // σ 0.1 m, tolerance 0.05 m, markings up to 15 m redrawn
  const io::MapData noisy = withHandDigitisedMarkings(map, config, 3);
  ASSERT_EQ(noisy.markings.size(), map.markings.size());
  double sum2 = 0.0, across2 = 0.0;
  for (std::size_t k = 0; k < 2000; ++k) {
    const auto& a = map.markings[k].points;
    const auto& b = noisy.markings[k].points;
    ASSERT_EQ(b.size(), 2U) << "a straight dash is its two ends";
    sum2 += (a.front() - b.front()).squaredNorm() + (a.back() - b.back()).squaredNorm();
    across2 += std::pow(0.5 * (b.front().y() + b.back().y()) - a[1].y(), 2);  // the dash's middle
  }
  // 8000 coordinates: σ within ~1 %; the middle of a dash is off by σ/√2 across (the mean
  // of its two ends), no longer exact.
  EXPECT_NEAR(std::sqrt(sum2 / (4.0 * 2000.0)), 0.1, 0.004);
  EXPECT_NEAR(std::sqrt(across2 / 2000.0), 0.1 / std::sqrt(2.0), 0.004);
  // The long line keeps its interior; its ends move.
  const auto& line_after = noisy.markings[2000].points;
  ASSERT_EQ(line_after.size(), straight.size());
  for (std::size_t i = 1; i + 1 < straight.size(); ++i) EXPECT_EQ(line_after[i], straight[i]);
  EXPECT_NE(line_after.front(), straight.front());
  // The arc (12 m, redrawn): clicked where it bends, a chord of sagitta 0.05 m on a 20 m
  // circle spans 2.8 m, so 5-6 vertices; with (almost) no noise every drawn point lies within
  // the tolerance of the redrawn polyline.
  const core::Polyline2 redrawn = withHandDigitisedMarkings(map, DigitisingConfig{1e-9}, 3).markings[2001].points;
  EXPECT_GE(redrawn.size(), 4U);
  EXPECT_LE(redrawn.size(), 8U);
  for (const Eigen::Vector2d& p : arc) {
    double nearest = 1e9;
    for (std::size_t i = 1; i < redrawn.size(); ++i) {
      const Eigen::Vector2d ab = redrawn[i] - redrawn[i - 1];
      const double u = std::clamp((p - redrawn[i - 1]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      nearest = std::min(nearest, (redrawn[i - 1] + u * ab - p).norm());
    }
    EXPECT_LE(nearest, 0.05 + 1e-6);
  }
  // Deterministic per seed; σ = 0 gives the map back; bad parameters are refused.
  EXPECT_EQ(withHandDigitisedMarkings(map, config, 3).markings[7].points.front(), noisy.markings[7].points.front());
  EXPECT_EQ(withHandDigitisedMarkings(map, DigitisingConfig{0.0}, 3).markings[7].points, map.markings[7].points);
  EXPECT_THROW(withHandDigitisedMarkings(map, DigitisingConfig{-0.1}, 3), std::invalid_argument);
  EXPECT_THROW(withHandDigitisedMarkings(map, DigitisingConfig{0.1, -0.05}, 3), std::invalid_argument);
}

TEST(Envelope, MapStylesChangeTheMapNotTheDrive) {
  const SimulatedDrive aerial_exact = simulateScenario("rural", 7);
  const SimulatedDrive hd = simulateScenario("rural-hd", 7);
  const SimulatedDrive aerial = simulateScenario("rural-aerial", 7);
  // The same road, route, prior and detections (the paint is the same)...
  ASSERT_EQ(hd.groundtruth.size(), aerial_exact.groundtruth.size());
  EXPECT_EQ(hd.odometry.back().pose.x, aerial_exact.odometry.back().pose.x);
  EXPECT_EQ(hd.detections[100].markings.size(), aerial_exact.detections[100].markings.size());
  EXPECT_EQ(aerial.detections[100].markings.front().points.front(),
            aerial_exact.detections[100].markings.front().points.front());
  // ...over maps drawn differently: whole dashed lines, or dashes with noisy ends.
  EXPECT_LT(hd.map.markings.size() * 5, aerial_exact.map.markings.size());
  ASSERT_EQ(aerial.map.markings.size(), aerial_exact.map.markings.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < aerial.map.markings.size(); ++k)
    worst = std::max(worst, (aerial.map.markings[k].points.front() - aerial_exact.map.markings[k].points.front()).norm());
  EXPECT_GT(worst, 0.2);
  EXPECT_LT(worst, 0.8);
  EXPECT_THROW(simulateScenario("rural-sketch", 7), std::invalid_argument);
  EXPECT_THROW(simulateScenario("rural+gentle", 7), std::invalid_argument);
}

TEST(Envelope, NoiseSuffixChangesTheDetectionsNotTheRoad) {
  const SimulatedDrive base = simulateScenario("rural", 7);
  const SimulatedDrive env = simulateScenario("rural+envelope", 7);
  const SimulatedDrive stress = simulateScenario("rural-hd+stress", 7);
  ASSERT_EQ(env.groundtruth.size(), base.groundtruth.size());
  EXPECT_EQ(env.groundtruth.back().pose.x, base.groundtruth.back().pose.x);
  EXPECT_EQ(stress.groundtruth.back().pose.x, base.groundtruth.back().pose.x);
  std::size_t unknown = 0;
  for (const auto& f : env.detections)
    for (const auto& m : f.markings) unknown += m.type == core::MarkingType::Unknown ? 1 : 0;
  EXPECT_GT(unknown, 0U);
  // The stress prior is further off than the envelope's (σ 5 m against 2.5 m).
  double env2 = 0.0, stress2 = 0.0;
  for (std::size_t i = 0; i < base.groundtruth.size(); ++i) {
    env2 += std::pow(env.odometry[i].pose.x - base.groundtruth[i].pose.x, 2);
    stress2 += std::pow(stress.odometry[i].pose.x - base.groundtruth[i].pose.x, 2);
  }
  EXPECT_GT(stress2, env2);
  // A shorter cut of the same scenario.
  ScenarioOptions cut;
  cut.length_km = 0.3;
  const SimulatedDrive short_drive = simulateScenario("rural", 7, cut);
  EXPECT_LT(short_drive.driven_length_m, 350.0);
  EXPECT_GT(short_drive.driven_length_m, 250.0);
  // A slow drive: 22 km/h at most, so 0.3 km take at least 49 s (490 frames at 10 Hz).
  cut.speed_limit_kmh = 22.0;
  const SimulatedDrive slow = simulateScenario("rural", 7, cut);
  double fastest = 0.0;
  for (std::size_t i = 1; i < slow.groundtruth.size(); ++i)
    fastest = std::max(fastest, std::hypot(slow.groundtruth[i].pose.x - slow.groundtruth[i - 1].pose.x,
                                           slow.groundtruth[i].pose.y - slow.groundtruth[i - 1].pose.y) / 0.1);
  EXPECT_LE(fastest, 22.0 / 3.6 + 0.05);
  EXPECT_GE(slow.groundtruth.size(), 490U);
}

}  // namespace
}  // namespace lanegeo::sim
