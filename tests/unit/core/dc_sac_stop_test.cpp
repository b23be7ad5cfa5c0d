// DC-SAC's adaptive stop (dc_sac.hpp): sampling ends once w² Σ 1/(|C_a||C_b|) reaches
// -ln(1 - stop_confidence).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core_test_scenes.hpp"
#include "lanegeo/core/dc_sac.hpp"

namespace lanegeo::core {
namespace {

DcSacConfig machineFreeConfig() {
  DcSacConfig cfg;
  cfg.time_budget_ms = 1e9;  // only the hypothesis bound: results independent of the machine
  return cfg;
}

/// The straight road's map points within 20 m ahead, as exact detections at x̄ = truth.
class DcSacStopStraightRoad : public ::testing::Test {
 protected:
  void SetUp() override {
    map_ = LaneMap::build(test::straightRoad(-50, 100));
    local_.build(*map_, pose_.translation(), 60.0, 1.0);
    for (std::size_t k = 0; k < local_.size(); ++k) {
      DalmrPoint p = local_.point(k);
      p.position = pose_.inverse().transform(p.position);
      if (p.position.x() > 0.0 && p.position.x() < 20.0) points_.push_back(p);
    }
  }
  std::shared_ptr<const LaneMap> map_;
  LocalMap local_;
  Pose2 pose_{10.3, 0.0, 0.0};  // between the 1 m resampling steps
  std::vector<DalmrPoint> points_;
};

TEST_F(DcSacStopStraightRoad, OneCandidateEachStopsAfterTheHandCountedHypotheses) {
  // Φ = (0.2 m, 0.2 m, 0.001 rad): a point at most 20 m ahead has its candidates within
  // 0.283 + 0.02 + τ 0.3 = 0.60 m, and the map's points are 1 m apart on lines 3.5 m apart:
  // exactly one candidate each, one compatible pair, u_s = 1. Every point is an inlier of
  // the identity (w = 1), so Σ u_s = k after k sampled hypotheses, and the stop needs
  // k ≥ -ln(0.001) = 6.908: 7 pairs drawn (all inside Φ, so scored) after the identity.
  ASSERT_GE(points_.size(), 30U);
  DcSacConfig cfg = machineFreeConfig();
  cfg.stop_min_pairs = 1;
  cfg.stop_confidence = 0.999;
  Xoshiro256ss rng(3);
  const DcSacResult r = runDcSac(points_, local_, pose_, {0.2, 0.2, 0.001}, cfg, rng);
  EXPECT_TRUE(r.stopped_confident);
  EXPECT_EQ(r.hypotheses_tried, 8U);
  EXPECT_EQ(r.pairs_drawn, 7U);
  EXPECT_NEAR(r.correction.x, 0.0, 1e-6);
  EXPECT_NEAR(r.correction.y, 0.0, 1e-6);
  EXPECT_NEAR(r.correction.yaw, 0.0, 1e-9);
  EXPECT_EQ(r.inliers, points_.size());
  // -ln(1 - 0.99) = 4.605: 5 after the identity.
  cfg.stop_confidence = 0.99;
  Xoshiro256ss rng2(3);
  EXPECT_EQ(runDcSac(points_, local_, pose_, {0.2, 0.2, 0.001}, cfg, rng2).hypotheses_tried, 6U);
}

TEST_F(DcSacStopStraightRoad, MinHypothesesAndOffAreRespected) {
  DcSacConfig cfg = machineFreeConfig();
  cfg.stop_min_pairs = 16;
  Xoshiro256ss a(3);
  const DcSacResult r16 = runDcSac(points_, local_, pose_, {0.2, 0.2, 0.001}, cfg, a);
  EXPECT_TRUE(r16.stopped_confident);
  EXPECT_EQ(r16.hypotheses_tried, 17U);  // 16 pairs drawn, all scored, and the identity
  cfg.stop_confidence = 0.0;  // off: the fixed count
  cfg.max_hypotheses = 200;
  Xoshiro256ss b(3);
  const DcSacResult off = runDcSac(points_, local_, pose_, {0.2, 0.2, 0.001}, cfg, b);
  EXPECT_FALSE(off.stopped_confident);
  EXPECT_EQ(off.hypotheses_tried, 200U);
  EXPECT_NEAR(off.correction.x, r16.correction.x, 1e-6);
  EXPECT_NEAR(off.correction.y, r16.correction.y, 1e-6);
}

/// The intersection of dc_sac_test, detected 1.2 m / -0.8 m / 0.05 rad off x̄, with
/// `outliers` random points per 8 inlier points.
DcSacResult intersectionSearch(int outliers_per_8, const DcSacConfig& cfg) {
  const auto map = LaneMap::build(test::intersection());
  Xoshiro256ss det_rng(11);
  const Pose2 truth{-24.0, -2.5, 0.03};
  std::vector<DetectedMarking> det = test::detect(test::intersection(), truth, 0.02, det_rng);
  std::size_t inlier_points = 0;
  for (const auto& d : det) inlier_points += d.points.size();
  test::addOutliers(det, static_cast<int>(inlier_points) * outliers_per_8 / 64, det_rng);  // 8 points each
  std::vector<DalmrPoint> points;
  for (std::size_t h = 0; h < det.size(); ++h) {
    const auto p = dalmrPoints(det[h].points, static_cast<std::uint32_t>(h), map->config().dalmr, 500, det[h].type);
    points.insert(points.end(), p.begin(), p.end());
  }
  const Pose2 predicted = truth.compose(Pose2{1.2, -0.8, 0.05}.inverse());
  LocalMap local;
  local.build(*map, predicted.translation(), 60.0, 1.0);
  Xoshiro256ss rng(5);
  return runDcSac(points, local, predicted, {5.0, 5.0, 0.2}, cfg, rng);
}

TEST(DcSacStop, OutliersMakeTheSearchLongerAndItStillFindsTheCorrection) {
  // Φ = (5 m, 5 m, 0.2 rad): candidates within ≈ 13 m. Outliers lower the best
  // hypothesis's inlier share w, and the stop needs 1/w² times the evidence.
  DcSacConfig cfg = machineFreeConfig();
  cfg.max_hypotheses = 1500;
  const DcSacResult clean = intersectionSearch(0, cfg);
  const DcSacResult noisy = intersectionSearch(8, cfg);  // as many outliers as inliers
  for (const DcSacResult* r : {&clean, &noisy}) {
    EXPECT_TRUE(r->stopped_confident);
    EXPECT_NEAR(r->correction.x, 1.2, 0.05);
    EXPECT_NEAR(r->correction.y, -0.8, 0.05);
    EXPECT_NEAR(r->correction.yaw, 0.05, 0.2 * test::kPi / 180.0);
  }
  EXPECT_GT(noisy.pairs_drawn, 2 * clean.pairs_drawn);
  EXPECT_LT(noisy.hypotheses_tried, 1500U);
  std::printf("pairs drawn: clean %zu, half outliers %zu; scored %zu, %zu\n", clean.pairs_drawn,
              noisy.pairs_drawn, clean.hypotheses_tried, noisy.hypotheses_tried);
}

}  // namespace
}  // namespace lanegeo::core
