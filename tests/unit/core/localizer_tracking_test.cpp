// The Localizer's tracking over whole synthetic drives: a start further off than Φ, a
// kidnapped prior, sparse frames, a failed solve (issue 10, items 1 and 6).
#include <gtest/gtest.h>

#include <cmath>

#include "core_test_scenes.hpp"
#include "lanegeo/core/localizer.hpp"

namespace lanegeo::core {
namespace {

using test::line;

/// A two-lane road along x drawn as aerial imagery draws it: solid edge lines at ±3.5 m,
/// the centre line as 3 m dashes every 9 m, and a stop line across each lane every 150 m.
std::vector<MapMarking> paintedRoad(double x0, double x1) {
  std::vector<MapMarking> m = {{1, MarkingType::Solid, line({x0, -3.5}, {x1, -3.5}, 2.0)},
                               {2, MarkingType::Solid, line({x0, 3.5}, {x1, 3.5}, 2.0)}};
  std::uint64_t id = 10;
  for (double x = x0; x + 3.0 <= x1; x += 9.0)
    m.push_back({id++, MarkingType::Dashed, line({x, 0.0}, {x + 3.0, 0.0}, 1.0)});
  for (double x = x0 + 75.0; x < x1; x += 150.0) {
    m.push_back({id++, MarkingType::Solid, line({x, -3.3}, {x, -0.2}, 0.5)});
    m.push_back({id++, MarkingType::Solid, line({x + 12.0, 0.2}, {x + 12.0, 3.3}, 0.5)});
  }
  return m;
}

struct Drive {
  std::vector<Pose2> truth;
  std::vector<Estimate> estimates;
};

/// Drives along the road's right lane (y = -1.75) at 10 m/s for `frames` frames at 10 Hz;
/// the prior is the truth plus the world offset `bias(k)`.
template <class Bias>
Drive run(Localizer& loc, const std::vector<MapMarking>& map, int frames, Bias bias,
          double keep_points = 1.0) {
  Xoshiro256ss rng(11);
  Drive d;
  for (int k = 0; k < frames; ++k) {
    const Pose2 truth{-400.0 + 1.0 * k, -1.75, 0.0};
    const Pose2 b = bias(k);
    Frame f;
    f.stamp = 0.1 * k;
    f.prior = Pose2{truth.x + b.x, truth.y + b.y, normalizeAngle(truth.yaw + b.yaw)};
    for (DetectedMarking& m : test::detect(map, truth, 0.05, rng))
      if (uniformReal(rng, 0.0, 1.0) < keep_points) f.markings.push_back(std::move(m));
    d.truth.push_back(truth);
    d.estimates.push_back(loc.process(f));
  }
  return d;
}

double lateralError(const Drive& d, std::size_t k) { return d.estimates[k].pose.y - d.truth[k].y; }

TEST(LocalizerTracking, ShortMarkingsShareTheirMapErrorInThePublishedCovariance) {
  // covariance.map_line_sigma_m: the landmarks on a short map marking (a 3 m dash) get k·j·σ²
  // of map variance in the published covariance; those on long lines none. Over a road of
  // long lines only the published covariance is the same with and without it, bit for bit;
  // over the painted road (dashes down the centre) it is wider across the road.
  const auto lateralVariances = [](const std::vector<MapMarking>& map, double sigma) {
    LocalizerConfig c = presetConfig("self_tuning_cov");
    c.covariance.map_line_sigma_m = sigma;
    Localizer loc(c, 3);
    loc.setMap(std::make_shared<LaneMap>(map));
    const Drive d = run(loc, map, 60, [](int) { return Pose2{0.3, 0.2, 0.0}; });
    std::vector<double> v;
    for (const Estimate& e : d.estimates) v.push_back(e.covariance(1, 1));  // world y: across
    return v;
  };
  const std::vector<MapMarking> lines = test::straightRoad(-500.0, 500.0);
  EXPECT_EQ(lateralVariances(lines, 0.06), lateralVariances(lines, 0.0));
  const std::vector<MapMarking> painted = paintedRoad(-500.0, 500.0);
  const std::vector<double> with = lateralVariances(painted, 0.06), without = lateralVariances(painted, 0.0);
  ASSERT_EQ(with.size(), without.size());
  std::size_t wider = 0;
  for (std::size_t k = 30; k < with.size(); ++k) wider += with[k] > 1.05 * without[k];
  EXPECT_EQ(wider, with.size() - 30) << "frames 30-59 with the dashes' share, σ_y² " << with.back() << " against "
                                     << without.back();
}

TEST(LocalizerTracking, StartTwoLanesOffIsReacquiredInTheRightLane) {
  const std::vector<MapMarking> map = paintedRoad(-500.0, 500.0);
  Localizer loc(presetConfig("self_tuning_cov"), 3);
  loc.setMap(std::make_shared<LaneMap>(map));
  // 6.5 m across (more than Φ's 5 m; the left edge line lies on the right one at 7 m),
  // 2 m along, constant.
  const Drive d = run(loc, map, 200, [](int) { return Pose2{2.0, 6.5, 0.0}; });
  std::size_t first_tracking = d.estimates.size();
  for (std::size_t k = 0; k < d.estimates.size(); ++k)
    if (d.estimates[k].state == TrackingState::Tracking) {
      first_tracking = k;
      break;
    }
  ASSERT_LT(first_tracking, 50U) << "never TRACKING; last reason: " << d.estimates.back().reason;
  // From TRACKING on, never in another lane, and at the end within centimetres.
  for (std::size_t k = first_tracking; k < d.estimates.size(); ++k)
    ASSERT_LT(std::abs(lateralError(d, k)), 0.5) << "frame " << k << ": " << d.estimates[k].reason;
  EXPECT_LT(std::abs(lateralError(d, d.estimates.size() - 1)), 0.1);
  EXPECT_LT(std::abs(d.estimates.back().pose.x - d.truth.back().x), 0.5);  // dashes and stop lines
}

TEST(LocalizerTracking, KidnappedPriorIsTrackedAgainWithinFiveSeconds) {
  const std::vector<MapMarking> map = paintedRoad(-500.0, 500.0);
  Localizer loc(presetConfig("self_tuning_cov"), 3);
  loc.setMap(std::make_shared<LaneMap>(map));
  // At frame 200 the prior jumps by 10 m and 0.2 rad and stays there.
  const Drive d = run(loc, map, 500, [](int k) {
    return k < 200 ? Pose2{0.8, 0.4, 0.0} : Pose2{0.8 + 6.0, 0.4 + 8.0, 0.2};
  });
  ASSERT_EQ(d.estimates[199].state, TrackingState::Tracking) << d.estimates[199].reason;
  std::size_t back = d.estimates.size();
  for (std::size_t k = 200; k < d.estimates.size(); ++k) {
    const Estimate& e = d.estimates[k];
    // test::detect leaves out the last sample of each marking, so every detected dash is
    // short by its sample step: along the road this scene holds the estimate ~0.5 m off
    // before the kidnap as well; across the road and in yaw it is exact.
    if (e.state == TrackingState::Tracking && std::abs(lateralError(d, k)) < 0.3 &&
        std::abs(e.pose.x - d.truth[k].x) < 1.0 && std::abs(e.pose.yaw) < 0.01) {
      back = k;
      break;
    }
  }
  ASSERT_LT(back, 250U) << "not tracking 5 s after the kidnap; reason at +5 s: " << d.estimates[250].reason;
  for (std::size_t k = back; k < d.estimates.size(); ++k)
    ASSERT_LT(std::abs(lateralError(d, k)), 0.5) << "frame " << k << ": " << d.estimates[k].reason;
  EXPECT_EQ(d.estimates.back().state, TrackingState::Tracking);
}

TEST(LocalizerTracking, SparseFramesKeepTracking) {
  // One marking in three, at random: 8-20 points a frame, far below state.min_inliers.
  const std::vector<MapMarking> map = paintedRoad(-500.0, 500.0);
  Localizer loc(presetConfig("self_tuning_cov"), 3);
  loc.setMap(std::make_shared<LaneMap>(map));
  const Drive d = run(loc, map, 300, [](int) { return Pose2{1.0, 1.0, 0.0}; }, 0.35);
  std::size_t lost = 0;
  for (std::size_t k = 60; k < d.estimates.size(); ++k)
    if (d.estimates[k].state == TrackingState::Lost) ++lost;
  EXPECT_EQ(lost, 0U) << d.estimates.back().reason;
  EXPECT_LT(std::abs(lateralError(d, d.estimates.size() - 1)), 0.1);
}

}  // namespace
}  // namespace lanegeo::core

namespace lanegeo::core {
namespace {

/// The intersection drive of FullMethodConvergesThroughAnIntersection; at frame `bad` the
/// detections are those seen from 1.3 m to the left of the truth (one frame's association
/// gone wrong): they fit the map there, so DC-SAC moves the pose confidently by 1.3 m.
std::vector<Estimate> wrongFrameAtTheJunction(const LocalizerConfig& config, int bad) {
  const std::vector<MapMarking> map = test::intersection();
  Localizer loc(config, 1);
  loc.setMap(LaneMap::build(map));
  Xoshiro256ss rng(5);
  const Pose2 bias{1.0, -0.8, 0.01};
  std::vector<Estimate> out;
  for (int k = 0; k <= bad; ++k) {
    const Pose2 truth{-45.0 + 1.0 * k, -2.5, 0.0};
    Frame f;
    f.stamp = 10.0 + 0.1 * k;
    f.prior = bias.compose(truth);
    f.markings = test::detect(map, k == bad ? truth.compose(Pose2{0.0, 1.3, 0.0}) : truth, 0.03, rng);
    out.push_back(loc.process(f));
  }
  return out;
}

TEST(Localizer, OneWrongFrameDoesNotMoveTheWindowWhenTheRecentFramesDisagree) {
  // The jump moves the whole window; the frames before the wrong one, stacked, fit the map
  // better where the track was, so the jump is not made (RelocalizationConfig::
  // min_history_points). With the test off it is made and the pose lands 1.3 m off.
  const LocalizerConfig checked = presetConfig("self_tuning_cov");
  LocalizerConfig unchecked = checked;
  unchecked.relocalization.min_history_points = 0;
  const int bad = 38;  // 7 m before the junction's centre: an informative scene
  const std::vector<Estimate> with = wrongFrameAtTheJunction(checked, bad);
  const std::vector<Estimate> without = wrongFrameAtTheJunction(unchecked, bad);
  ASSERT_EQ(with[bad - 1].state, TrackingState::Tracking);
  EXPECT_TRUE(without[bad].relocalized) << without[bad].reason;
  EXPECT_GT(without[bad].pose.y - (-2.5), 1.0);
  EXPECT_FALSE(with[bad].relocalized) << with[bad].reason;
  EXPECT_LT(std::abs(with[bad].pose.y - (-2.5)), 0.5) << with[bad].reason;
}

}  // namespace
}  // namespace lanegeo::core
