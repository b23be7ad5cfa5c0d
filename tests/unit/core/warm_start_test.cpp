// Localizer::snapshot / warmStart (track_snapshot.hpp): a track handed to a fresh Localizer
// after a gap goes on at the track's error (TRACKING as it was), where a cold start is
// at the odometry's bias along the road; unusable snapshots are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>

#include "core_test_scenes.hpp"
#include "lanegeo/core/localizer.hpp"

namespace lanegeo::core {
namespace {

using test::line;

/// Solid edge and centre lines (nothing fixes the position along the road) and, at the
/// start only, a stop line across the right lane every 10 m from x = -395 to -345 m.
std::vector<MapMarking> roadWithStopLinesAtTheStart(double x0, double x1) {
  std::vector<MapMarking> m = {{1, MarkingType::Solid, line({x0, -3.5}, {x1, -3.5}, 2.0)},
                               {2, MarkingType::Solid, line({x0, 3.5}, {x1, 3.5}, 2.0)},
                               {3, MarkingType::Solid, line({x0, 0.0}, {x1, 0.0}, 2.0)}};
  std::uint64_t id = 10;
  for (double x = -395.0; x <= -345.0; x += 10.0)
    m.push_back({id++, MarkingType::Solid, line({x, -3.3}, {x, -0.2}, 0.5)});
  return m;
}

// The right lane at 10 m/s, 10 Hz; the odometry is the truth shifted by 2.5 m along and
// 0.8 m across the road (its global bias). The stop lines are behind the vehicle from
// frame ~55 on: from there the track holds the position along the road, a cold start
// cannot know it.
const Pose2 kBias{2.5, 0.8, 0.0};
Pose2 truthAt(int k) { return {-400.0 + 1.0 * k, -1.75, 0.0}; }

Frame frameAt(const std::vector<MapMarking>& map, int k, Xoshiro256ss& rng) {
  const Pose2 t = truthAt(k);
  Frame f;
  f.stamp = 0.1 * k;
  f.prior = Pose2{t.x + kBias.x, t.y + kBias.y, t.yaw};
  f.markings = test::detect(map, t, 0.05, rng);
  return f;
}

double alongError(const Estimate& e, int k) { return std::abs(e.pose.x - truthAt(k).x); }
double acrossError(const Estimate& e, int k) { return std::abs(e.pose.y - truthAt(k).y); }

TEST(WarmStart, HandedTrackGoesOnAfterAGapWhereAColdStartIsAtTheBias) {
  const auto map = roadWithStopLinesAtTheStart(-500.0, 500.0);
  const auto lane_map = std::make_shared<LaneMap>(map);
  Xoshiro256ss rng(5);
  Localizer first(presetConfig("self_tuning_cov"), 3);
  first.setMap(lane_map);
  double along = 0.0, across = 0.0;  // the first Localizer's worst errors over its last 2 s
  for (int k = 0; k < 150; ++k) {
    const Estimate e = first.process(frameAt(map, k, rng));
    if (k >= 130) {
      ASSERT_EQ(e.state, TrackingState::Tracking) << "frame " << k << ": " << e.reason;
      along = std::max(along, alongError(e, k));
      across = std::max(across, acrossError(e, k));
    }
  }
  ASSERT_LT(along, 0.5);  // the scene works: the stop lines fixed the position along
  const TrackSnapshot snap = first.snapshot();
  ASSERT_TRUE(snap.valid);
  EXPECT_DOUBLE_EQ(snap.stamp, 14.9);
  EXPECT_EQ(snap.state, TrackingState::Tracking);
  EXPECT_EQ(snap.corrections.size(), presetConfig("self_tuning_cov").covariance.window_frames);
  EXPECT_EQ(trackSnapshotProblem(snap), "");

  // 2 s of frames nobody processed (the handover), then fresh Localizers, warm and cold.
  for (int k = 150; k < 170; ++k) frameAt(map, k, rng);
  Localizer warm(presetConfig("self_tuning_cov"), 3), cold(presetConfig("self_tuning_cov"), 3);
  warm.setMap(lane_map);
  cold.setMap(lane_map);
  ASSERT_TRUE(warm.warmStart(snap));
  EXPECT_EQ(warm.state(), TrackingState::Tracking);  // the self-tuned search area absorbs the gap
  const Frame f = frameAt(map, 170, rng);
  const Estimate w = warm.process(f);
  const Estimate c = cold.process(f);
  std::cout << "before the gap: along " << along << " m, across " << across << " m; first frame after:"
            << " warm " << alongError(w, 170) << " / " << acrossError(w, 170) << " m, cold "
            << alongError(c, 170) << " / " << acrossError(c, 170) << " m (" << toString(c.state) << ")\n";
  EXPECT_NE(w.state, TrackingState::Initializing) << w.reason;
  EXPECT_TRUE(w.pose_valid);
  EXPECT_LE(alongError(w, 170), along + 0.1);
  EXPECT_LE(acrossError(w, 170), across + 0.05);
  EXPECT_GT(alongError(c, 170), 2.0);  // the odometry's bias: what the warm start avoids
  // ... and it stays on the track, TRACKING, over the next second.
  for (int k = 171; k < 180; ++k) {
    const Estimate e = warm.process(frameAt(map, k, rng));
    EXPECT_EQ(e.state, TrackingState::Tracking) << "frame " << k << ": " << e.reason;
    EXPECT_LE(alongError(e, k), along + 0.1) << "frame " << k;
    EXPECT_LE(acrossError(e, k), across + 0.05) << "frame " << k;
  }
}

/// Solid edges at ±3.5 m and a dashed centre line (2 m dashes every 4.5 m, one marking
/// each, as on an aerial map: their ends fix the position along the road).
std::vector<MapMarking> dashedRoad(double x0, double x1) {
  std::vector<MapMarking> m = {{1, MarkingType::Solid, line({x0, -3.5}, {x1, -3.5}, 2.0)},
                               {2, MarkingType::Solid, line({x0, 3.5}, {x1, 3.5}, 2.0)}};
  std::uint64_t id = 10;
  for (double x = x0; x + 2.0 <= x1; x += 4.5) m.push_back({id++, MarkingType::Dashed, line({x, 0.0}, {x + 2.0, 0.0}, 1.0)});
  return m;
}

/// The map's own points (every marking's ends included, unlike test::detect's sampling)
/// 3-30 m ahead at `pose`, in the vehicle frame, with Gaussian noise σ per coordinate.
std::vector<DetectedMarking> mapPointsInView(const std::vector<MapMarking>& map, const Pose2& pose,
                                             double sigma, Xoshiro256ss& rng) {
  std::vector<DetectedMarking> out;
  for (const MapMarking& m : map) {
    DetectedMarking d;
    d.type = m.type;
    for (const Eigen::Vector2d& p : m.points) {
      const Eigen::Vector2d v = pose.inverse().transform(p);
      if (v.x() < 3.0 || v.x() > 30.0) continue;
      const double nx = sigma * standardNormal(rng);
      d.points.push_back(v + Eigen::Vector2d(nx, sigma * standardNormal(rng)));
    }
    if (d.points.size() >= 2) out.push_back(d);
  }
  return out;
}

// A TRACKING track handed over after a gap over which the odometry drifted 0.4 m along and
// 0.6 m across the road (beyond nearest-neighbour association's τ = 0.3 m, well inside a
// dash period). Its first frame re-acquires over the handover's drift (±2 m: Φ ·
// warm_start_search_scale) and goes on with the self-tuned area; without re-acquisition the
// first state.warm_start_frames search the box Φ · warm_start_search_scale (2 m, 2 m,
// 0.08 rad). Either way the track is back at once, TRACKING throughout; with neither, the
// first frame's nearest-neighbour association misses.
TEST(WarmStart, TheFirstFramesAfterAHandoverSearchTheHandoversDrift) {
  const auto map = dashedRoad(-100.0, 200.0);
  const auto lane_map = std::make_shared<LaneMap>(map);
  const LocalizerConfig config = presetConfig("self_tuning_cov");
  const Pose2 bias{2.5, 0.8, 0.0}, drifted{2.9, 0.2, 0.0};  // odometry - truth, before / after
  const auto truth = [](int k) { return Pose2{1.0 * k, -1.75, 0.0}; };
  TrackSnapshot snap;
  snap.valid = true;
  snap.stamp = 2.0;
  snap.pose = truth(20);
  snap.odometry = Pose2{truth(20).x + bias.x, truth(20).y + bias.y, 0.0};
  snap.covariance = Eigen::Vector3d(0.01, 0.0025, 1e-5).asDiagonal();
  snap.state = TrackingState::Tracking;
  const auto run = [&](std::size_t warm_frames, bool reacquisition) {
    LocalizerConfig c = config;
    c.state.warm_start_frames = warm_frames;
    c.reacquisition.enabled = reacquisition;
    Localizer loc(c, 3);
    loc.setMap(lane_map);
    Xoshiro256ss rng(11);
    std::vector<Estimate> out;
    EXPECT_TRUE(loc.warmStart(snap));
    for (int k = 35; k < 45; ++k) {  // 1.5 s later
      Frame f;
      f.stamp = 0.1 * k;
      f.prior = Pose2{truth(k).x + drifted.x, truth(k).y + drifted.y, 0.0};
      f.markings = mapPointsInView(map, truth(k), 0.03, rng);
      out.push_back(loc.process(f));
    }
    return out;
  };
  const std::vector<Estimate> reacquired = run(3, true), boxed = run(3, false), nearest = run(0, false);
  EXPECT_TRUE(reacquired.front().reacquired) << reacquired.front().reason;
  EXPECT_NE(reacquired.front().reason.find("±2 m"), std::string::npos) << reacquired.front().reason;
  for (std::size_t j = 0; j < reacquired.size(); ++j) {
    const int k = 35 + static_cast<int>(j);
    for (const Estimate* e : {&reacquired[j], &boxed[j]}) {
      EXPECT_EQ(e->state, TrackingState::Tracking) << "frame " << k << ": " << e->reason;
      EXPECT_LE((e->pose.translation() - truth(k).translation()).norm(), 0.15) << "frame " << k << ": " << e->reason;
    }
    // Re-acquired: the self-tuned area (small on a straight road) from the first frame on.
    EXPECT_LT(reacquired[j].search_area.x_m, 0.4 * config.dcsac.search_x_m) << "frame " << k;
    if (j < 3) {
      EXPECT_GE(boxed[j].search_area.x_m, 0.4 * config.dcsac.search_x_m - 1e-12) << "frame " << k;
      EXPECT_GE(boxed[j].search_area.y_m, 0.4 * config.dcsac.search_y_m - 1e-12) << "frame " << k;
    }
  }
  EXPECT_LT(boxed.back().search_area.x_m, 0.4 * config.dcsac.search_x_m);  // self-tuned again
  EXPECT_GT((nearest.front().pose.translation() - truth(35).translation()).norm(), 0.4) << nearest.front().reason;
}

TEST(WarmStart, SnapshotOfAFreshLocalizerIsRefused) {
  Localizer fresh;
  const TrackSnapshot s = fresh.snapshot();
  EXPECT_FALSE(s.valid);
  EXPECT_NE(trackSnapshotProblem(s), "");
  Localizer other;
  EXPECT_FALSE(other.warmStart(s));
  EXPECT_EQ(other.state(), TrackingState::Initializing);
  EXPECT_FALSE(other.snapshot().valid);
}

TEST(WarmStart, NonFiniteOrOutOfRangeSnapshotsAreRefused) {
  TrackSnapshot good;
  good.valid = true;
  good.stamp = 1.0;
  good.state = TrackingState::Tracking;
  EXPECT_EQ(trackSnapshotProblem(good), "");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  TrackSnapshot s = good;
  s.pose.x = nan;
  EXPECT_EQ(trackSnapshotProblem(s), "pose is not finite");
  s = good;
  s.odometry.yaw = nan;
  EXPECT_EQ(trackSnapshotProblem(s), "odometry pose is not finite");
  s = good;
  s.covariance(1, 1) = 0.0;
  EXPECT_EQ(trackSnapshotProblem(s), "covariance diagonal is not positive");
  s = good;
  s.state = static_cast<TrackingState>(7);
  EXPECT_EQ(trackSnapshotProblem(s), "tracking state is out of range");
  s = good;
  s.corrections = {Pose2{0.0, nan, 0.0}};
  EXPECT_NE(trackSnapshotProblem(s), "");
  Localizer loc;
  EXPECT_FALSE(loc.warmStart(s));
  EXPECT_FALSE(loc.snapshot().valid);
}

TEST(WarmStart, EveryStateResumesAsItWas) {
  for (TrackingState state : {TrackingState::Tracking, TrackingState::Degraded, TrackingState::Lost,
                              TrackingState::Initializing}) {
    TrackSnapshot s;
    s.valid = true;
    s.stamp = 3.0;
    s.pose = {10.0, -1.75, 0.0};
    s.odometry = {12.0, -1.0, 0.0};
    s.state = state;
    Localizer loc;
    ASSERT_TRUE(loc.warmStart(s));
    EXPECT_EQ(loc.state(), state) << toString(state);
    const TrackSnapshot back = loc.snapshot();
    EXPECT_TRUE(back.valid);
    EXPECT_DOUBLE_EQ(back.stamp, 3.0);
    // The window's seed frame: the gauge prior at the track's pose (σ 3 m, 1/9 m⁻²) and the
    // weak absolute prior at the odometry pose 2 m along, 0.75 m across (σ 75 m) give
    // pose + offset · (1/5625) / (1/9 + 1/5625) = pose + offset · 9 / 5634.
    EXPECT_NEAR(back.pose.x, 10.0 + 2.0 * 9.0 / 5634.0, 1e-6);
    EXPECT_NEAR(back.pose.y, -1.75 + 0.75 * 9.0 / 5634.0, 1e-6);
    EXPECT_DOUBLE_EQ(back.odometry.x, 12.0);
  }
}

}  // namespace
}  // namespace lanegeo::core
