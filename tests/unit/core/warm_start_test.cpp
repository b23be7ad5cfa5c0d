// Localizer::snapshot / warmStart (track_snapshot.hpp): a track handed to a fresh Localizer
// after a gap goes on at the track's error (DEGRADED, then TRACKING), where a cold start is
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
  EXPECT_EQ(warm.state(), TrackingState::Degraded);  // blind for the gap: full search area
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
  // ... and it stays on the track over the next second, TRACKING again after
  // recover_after_frames good frames.
  for (int k = 171; k < 180; ++k) {
    const Estimate e = warm.process(frameAt(map, k, rng));
    if (k >= 173) {
      EXPECT_EQ(e.state, TrackingState::Tracking) << "frame " << k << ": " << e.reason;
    }
    EXPECT_LE(alongError(e, k), along + 0.1) << "frame " << k;
    EXPECT_LE(acrossError(e, k), across + 0.05) << "frame " << k;
  }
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

TEST(WarmStart, TrackingResumesDegradedOtherStatesAsTheyWere) {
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
    EXPECT_EQ(loc.state(), state == TrackingState::Tracking ? TrackingState::Degraded : state) << toString(state);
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
