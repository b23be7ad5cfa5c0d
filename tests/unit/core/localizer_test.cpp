#include "lanegeo/core/localizer.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <stdexcept>

#include "core_test_scenes.hpp"

namespace lanegeo::core {
namespace {

TEST(Presets, NamesAndBadName) {
  const std::vector<std::string> names = presetNames();
  EXPECT_EQ(names, (std::vector<std::string>{"nn", "dcsac", "self_tuning", "self_tuning_cov", "dcs", "gnc",
                                               "convex_relaxation"}));
  for (const std::string& n : names) {
    const LocalizerConfig c = presetConfig(n);
    EXPECT_EQ(c.preset, n);
    EXPECT_NO_THROW(validateConfig(c));
  }
  try {
    presetConfig("bogus");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'bogus'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("self_tuning_cov"), std::string::npos);
  }
}

TEST(Presets, WhatEachPresetSwitches) {
  EXPECT_TRUE(presetConfig("nn").dcsac.maxArea().isZero());
  EXPECT_FALSE(presetConfig("dcsac").self_tuning.enabled);
  EXPECT_DOUBLE_EQ(presetConfig("dcsac").dcsac.search_x_m, 5.0);
  EXPECT_DOUBLE_EQ(presetConfig("dcsac").dcsac.search_yaw_rad, 0.2);
  EXPECT_FALSE(presetConfig("self_tuning").covariance.enabled);
  EXPECT_TRUE(presetConfig("self_tuning").self_tuning.enabled);
  EXPECT_TRUE(presetConfig("self_tuning_cov").covariance.enabled);
  EXPECT_EQ(presetConfig("dcs").graph.robust_loss, RobustLoss::Dcs);
  EXPECT_EQ(presetConfig("gnc").graph.robust_loss, RobustLoss::GncTls);
  EXPECT_EQ(presetConfig("convex_relaxation").graph.robust_loss, RobustLoss::ConvexRelaxation);
  EXPECT_DOUBLE_EQ(presetConfig("convex_relaxation").graph.nonholonomic_sigma_mps, 0.0);  // not in its SDP
  EXPECT_DOUBLE_EQ(presetConfig("gnc").graph.nonholonomic_sigma_mps, presetConfig("self_tuning_cov").graph.nonholonomic_sigma_mps);
}

TEST(Presets, InvalidConfigThrowsNamingTheField) {
  LocalizerConfig c;
  c.self_tuning.s_min_per_m = 0.1;
  try {
    Localizer loc(c, 1);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("self_tuning.s_min_per_m"), std::string::npos);
  }
}

/// Drives along the straight road at 1 m per frame with perfect odometry.
class LocalizerBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    road_ = test::straightRoad(-100.0, 2000.0);
    loc_.setMap(LaneMap::build(road_));
    for (int k = 0; k < 8; ++k) ASSERT_EQ(good().status, FrameStatus::Ok) << "warm-up frame " << k;
  }
  Frame frameAt(double x) {
    Frame f;
    f.stamp = stamp_;
    f.prior = Pose2{x, 0.0, 0.0};
    f.markings = test::detect(road_, f.prior, 0.02, rng_);
    return f;
  }
  Estimate good() {
    stamp_ += 0.1;
    x_ += 1.0;
    const Estimate e = loc_.process(frameAt(x_));
    EXPECT_TRUE(e.frame_used);
    EXPECT_LT(std::abs(e.pose.y), 0.05);
    EXPECT_LT(std::abs(e.pose.x - x_), 0.1);
    return e;
  }
  void expectRecovers() {
    const Estimate e = good();
    EXPECT_EQ(e.status, FrameStatus::Ok) << e.reason;
    EXPECT_FALSE(e.predict_only);
  }
  std::vector<MapMarking> road_;
  Localizer loc_{presetConfig("self_tuning_cov"), 7};
  Xoshiro256ss rng_{3};
  double stamp_ = 100.0, x_ = 0.0;
};

TEST_F(LocalizerBadInput, NanPriorIsSkipped) {
  Frame f = frameAt(x_ + 1.0);
  f.stamp = stamp_ + 0.05;
  f.prior.yaw = NAN;
  const Estimate e = loc_.process(f);
  EXPECT_EQ(e.status, FrameStatus::InvalidPrior);
  EXPECT_FALSE(e.frame_used);
  EXPECT_TRUE(e.pose.isFinite());
  EXPECT_NE(e.reason.find("prior"), std::string::npos);
  expectRecovers();
}

TEST_F(LocalizerBadInput, AbsurdPriorIsSkipped) {
  Frame f = frameAt(x_ + 1.0);
  f.stamp = stamp_ + 0.05;
  f.prior.x = 1e12;
  EXPECT_EQ(loc_.process(f).status, FrameStatus::InvalidPrior);
  expectRecovers();
}

TEST_F(LocalizerBadInput, OutOfOrderAndNanStampsAreSkipped) {
  Frame f = frameAt(x_);
  f.stamp = stamp_ - 1.0;
  const Estimate e = loc_.process(f);
  EXPECT_EQ(e.status, FrameStatus::OutOfOrder);
  EXPECT_NE(e.reason.find("not after"), std::string::npos);
  f.stamp = stamp_;  // equal is out of order too
  EXPECT_EQ(loc_.process(f).status, FrameStatus::OutOfOrder);
  f.stamp = NAN;
  EXPECT_EQ(loc_.process(f).status, FrameStatus::InvalidStamp);
  expectRecovers();
}

TEST_F(LocalizerBadInput, BadPointsAndPolylinesAreDropped) {
  stamp_ += 0.1;
  x_ += 1.0;
  Frame f = frameAt(x_);
  f.markings[0].points[3] = Eigen::Vector2d(NAN, 1.0);
  f.markings[0].points[4] = Eigen::Vector2d(INFINITY, 1.0);
  f.markings[1].points.insert(f.markings[1].points.begin() + 2, f.markings[1].points[2]);  // duplicate
  f.markings.push_back({MarkingType::Solid, 1.0F, {{5.0, 0.0}}});                        // 1 point
  f.markings.push_back({MarkingType::Solid, 1.0F, {{5.0, 0.0}, {5.0, 0.0}}});            // zero length
  f.markings.push_back({MarkingType::Solid, 1.0F, {{1e9, 0.0}, {1e9 + 1, 0.0}}});        // absurd range
  const Estimate e = loc_.process(f);
  EXPECT_EQ(e.status, FrameStatus::Ok) << e.reason;
  EXPECT_EQ(e.counts.dropped_polylines, 3U);
  EXPECT_EQ(e.counts.dropped_points, 2U + 1U + 1U + 2U);
  EXPECT_FALSE(e.warnings.empty());
  EXPECT_LT(std::abs(e.pose.y), 0.05);
  expectRecovers();
}

TEST_F(LocalizerBadInput, EmptyFrameIsPredictOnly) {
  stamp_ += 0.1;
  x_ += 1.0;
  Frame f = frameAt(x_);
  f.markings.clear();
  const Estimate e = loc_.process(f);
  EXPECT_EQ(e.status, FrameStatus::NoDetections);
  EXPECT_TRUE(e.predict_only);
  EXPECT_TRUE(e.frame_used);
  EXPECT_LT(std::abs(e.pose.x - x_), 0.1);
  expectRecovers();
}

TEST_F(LocalizerBadInput, PriorJumpIsSkipped) {
  Frame f = frameAt(x_ + 1.0);
  f.stamp = stamp_ + 0.05;
  f.prior = Pose2{50000.0, 50000.0, 0.0};
  const Estimate e = loc_.process(f);
  EXPECT_EQ(e.status, FrameStatus::InvalidPrior);
  EXPECT_NE(e.reason.find("jumped"), std::string::npos);
  expectRecovers();
}

TEST_F(LocalizerBadInput, PriorJumpThatStaysRestartsTheTrackAtItsThirdFrame) {
  // The prior re-fixes 600 m further down the road and stays there (the road is straight,
  // so the detections there match the map as well): frames 1 and 2 are skipped, the 3rd
  // (input.prior_jump_restart_frames) restarts the track from its prior, and it localizes.
  x_ += 600.0;
  for (int k = 0; k < 2; ++k) {
    stamp_ += 0.1;
    x_ += 1.0;
    const Estimate skipped = loc_.process(frameAt(x_));
    EXPECT_EQ(skipped.status, FrameStatus::InvalidPrior) << k;
    EXPECT_FALSE(skipped.frame_used);
  }
  stamp_ += 0.1;
  x_ += 1.0;
  const Estimate restarted = loc_.process(frameAt(x_));
  EXPECT_TRUE(restarted.frame_used) << restarted.reason;
  EXPECT_NE(restarted.reason.find("track restarted"), std::string::npos) << restarted.reason;
  for (int k = 0; k < 10; ++k) good();  // on the road again: |y| < 5 cm, |x - x_| < 10 cm
}

TEST_F(LocalizerBadInput, PriorJumpsThatDoNotStayNeverRestart) {
  // Two frames far away, then back: the run of jumped frames ends, the track goes on. (The
  // next good frame keeps the drive's 10 m/s: 1 m in 0.1 s, the skipped frames between.)
  for (int k = 0; k < 2; ++k) {
    Frame f;
    f.stamp = stamp_ + 0.05 + 0.01 * k;
    f.prior = Pose2{50000.0, 50000.0, 0.0};
    EXPECT_EQ(loc_.process(f).status, FrameStatus::InvalidPrior);
  }
  expectRecovers();
}

TEST_F(LocalizerBadInput, PriorJumpsFarFromEachOtherNeverRestart) {
  // Three far-away frames that are not near each other (a glitching prior): skipped each.
  for (int k = 0; k < 3; ++k) {
    Frame f;  // no detections: the fixture's noise draws stay those of the other tests
    f.stamp = stamp_ + 0.05 + 0.01 * k;
    f.prior = Pose2{5000.0 * (k + 1), 0.0, 0.0};
    EXPECT_EQ(loc_.process(f).status, FrameStatus::InvalidPrior) << k;
  }
  expectRecovers();
}

TEST_F(LocalizerBadInput, PoseOutsideTheMapIsPredictOnly) {
  loc_.setMap(LaneMap::build(test::straightRoad(5000.0, 6000.0)));  // no marking near us
  stamp_ += 0.1;
  x_ += 1.0;
  const Estimate e = loc_.process(frameAt(x_));
  EXPECT_EQ(e.status, FrameStatus::OutsideMap);
  EXPECT_TRUE(e.predict_only);
  EXPECT_EQ(e.counts.local_map_points, 0U);
  EXPECT_LT(std::abs(e.pose.x - x_), 0.1);
  loc_.setMap(LaneMap::build(road_));
  expectRecovers();
}

TEST_F(LocalizerBadInput, CapsBoundThePointsOfAFrame) {
  stamp_ += 0.1;
  x_ += 1.0;
  Frame f = frameAt(x_);
  for (int k = 0; k < 300; ++k) f.markings.push_back(f.markings[0]);  // ~9000 points
  const Estimate e = loc_.process(f);
  EXPECT_LE(e.counts.detection_points, presetConfig("self_tuning_cov").input.max_points_per_frame);
  EXPECT_GT(e.counts.dropped_polylines, 0U);
  EXPECT_FALSE(e.warnings.empty());
  expectRecovers();
}

TEST_F(LocalizerBadInput, NoMapIsPredictOnlyAndMapCanReturn) {
  loc_.setMap(nullptr);
  stamp_ += 0.1;
  x_ += 1.0;
  const Estimate e = loc_.process(frameAt(x_));
  EXPECT_EQ(e.status, FrameStatus::NoMap);
  EXPECT_TRUE(e.predict_only);
  loc_.setMap(LaneMap::build(road_));
  expectRecovers();
}

TEST(Localizer, FullMethodConvergesThroughAnIntersection) {
  const std::vector<MapMarking> map = test::intersection();
  Localizer loc(presetConfig("self_tuning_cov"), 1);
  loc.setMap(LaneMap::build(map));
  Xoshiro256ss rng(5);
  const Pose2 bias{1.0, -0.8, 0.01};  // constant odometry offset (world)
  Estimate e;
  for (int k = 0; k <= 40; ++k) {
    const Pose2 truth{-45.0 + 1.0 * k, -2.5, 0.0};
    Frame f;
    f.stamp = 10.0 + 0.1 * k;
    f.prior = bias.compose(truth);
    f.markings = test::detect(map, truth, 0.03, rng);
    e = loc.process(f);
    ASSERT_TRUE(e.pose.isFinite());
  }
  const Pose2 err = Pose2{-5.0, -2.5, 0.0}.between(e.pose);
  EXPECT_LT(err.translation().norm(), 0.10) << e.reason;
  EXPECT_LT(std::abs(err.yaw), 0.005);
  EXPECT_EQ(e.state, TrackingState::Tracking);
  EXPECT_EQ(e.covariance.rows(), 3);
  EXPECT_GT(e.covariance.determinant(), 0.0);
}

TEST(Localizer, SearchesTheFullAreaWhileInitializingThenSelfTunes) {
  // A straight road: S ≈ 0, so a self-tuned Φ_i (Eq. 8) would be nearly zero. While
  // INITIALIZING the full Φ = (5 m, 5 m, 0.2 rad) is searched instead (the prior may be
  // metres off); once TRACKING, Φ_i is self-tuned again and smaller than Φ.
  const std::vector<MapMarking> map = test::straightRoad(-100.0, 200.0);
  const LocalizerConfig config = presetConfig("self_tuning_cov");
  Localizer loc(config, 1);
  loc.setMap(LaneMap::build(map));
  Xoshiro256ss rng(11);
  const SearchArea full = config.dcsac.maxArea();
  bool tracked = false;
  for (int k = 0; k < 30; ++k) {
    const Pose2 truth{1.0 * k, 0.0, 0.0};
    Frame f;
    f.stamp = 1.0 + 0.1 * k;
    f.prior = Pose2{0.0, 0.6, 0.0}.compose(truth);
    f.markings = test::detect(map, truth, 0.02, rng);
    const TrackingState before = loc.state();
    const Estimate e = loc.process(f);
    if (before == TrackingState::Initializing) {
      EXPECT_EQ(e.search_area.x_m, full.x_m) << k;
      EXPECT_EQ(e.search_area.y_m, full.y_m) << k;
      EXPECT_EQ(e.search_area.yaw_rad, full.yaw_rad) << k;
    } else if (before == TrackingState::Tracking) {
      tracked = true;
      EXPECT_LT(e.search_area.x_m, 0.5 * full.x_m) << k;
    }
  }
  EXPECT_TRUE(tracked) << "never reached TRACKING";
}

TEST(Localizer, ResetForgetsTheTrack) {
  Localizer loc(presetConfig("nn"), 1);
  loc.setMap(LaneMap::build(test::straightRoad(0, 100)));
  Frame f;
  f.stamp = 5.0;
  f.prior = Pose2{10.0, 0.0, 0.0};
  EXPECT_TRUE(loc.process(f).frame_used);
  EXPECT_EQ(loc.process(f).status, FrameStatus::OutOfOrder);
  loc.reset();
  EXPECT_EQ(loc.state(), TrackingState::Initializing);
  EXPECT_TRUE(loc.process(f).frame_used);  // same stamp accepted after reset
}

}  // namespace
}  // namespace lanegeo::core
