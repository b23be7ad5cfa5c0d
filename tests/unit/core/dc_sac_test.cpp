#include "lanegeo/core/dc_sac.hpp"

#include <gtest/gtest.h>

#include "core_test_scenes.hpp"
#include "lanegeo/core/polyline.hpp"

namespace lanegeo::core {
namespace {

std::vector<DalmrPoint> dalmr(const std::vector<DetectedMarking>& det, const LaneMap& map) {
  std::vector<DalmrPoint> out;
  for (std::size_t h = 0; h < det.size(); ++h) {
    const CleanedPolyline c = cleanPolyline(det[h].points, 0.01);
    if (c.points.size() < 2) continue;
    const auto p = dalmrPoints(c.points, static_cast<std::uint32_t>(h), map.config().dalmr, 500, det[h].type);
    out.insert(out.end(), p.begin(), p.end());
  }
  return out;
}

DcSacConfig deterministicConfig() {
  DcSacConfig cfg;
  cfg.max_hypotheses = 1500;
  cfg.time_budget_ms = 1e9;  // only the hypothesis bound: results independent of the machine
  return cfg;
}

TEST(TwoPointTransform, ByHand) {
  const Pose2 t = twoPointTransform({0, 0}, {1, 0}, {2, 3}, {2, 4});
  EXPECT_NEAR(t.yaw, test::kPi / 2, 1e-12);
  EXPECT_NEAR(t.x, 2.0, 1e-12);
  EXPECT_NEAR(t.y, 3.0, 1e-12);
}

class DcSacIntersection : public ::testing::Test {
 protected:
  void SetUp() override {
    map_ = LaneMap::build(test::intersection());
    Xoshiro256ss rng(11);
    const Pose2 truth{-24.0, -2.5, 0.03};
    std::vector<DetectedMarking> det = test::detect(test::intersection(), truth, 0.02, rng);
    std::size_t inlier_points = 0;
    for (const auto& d : det) inlier_points += d.points.size();
    const int outliers = static_cast<int>(inlier_points / 8);  // 8 points each: 50 % outliers
    test::addOutliers(det, outliers, rng);
    points_ = dalmr(det, *map_);
    true_delta_ = Pose2{1.2, -0.8, 0.05};
    predicted_ = truth.compose(true_delta_.inverse());  // x = x̄ ⊕ ΔT
    local_.build(*map_, predicted_.translation(), 60.0, 1.0);
  }
  std::shared_ptr<const LaneMap> map_;
  std::vector<DalmrPoint> points_;
  Pose2 true_delta_, predicted_;
  LocalMap local_;
};

TEST_F(DcSacIntersection, RecoversKnownCorrectionWithHalfOutliers) {
  Xoshiro256ss rng(5);
  const DcSacResult r = runDcSac(points_, local_, predicted_, {5.0, 5.0, 0.2}, deterministicConfig(), rng);
  EXPECT_NEAR(r.correction.x, true_delta_.x, 0.05);
  EXPECT_NEAR(r.correction.y, true_delta_.y, 0.05);
  EXPECT_NEAR(r.correction.yaw, true_delta_.yaw, 0.2 * test::kPi / 180.0);
  EXPECT_GT(r.inliers, points_.size() * 4 / 10);
  EXPECT_LE(r.inliers, points_.size());
  EXPECT_GT(r.hypotheses_tried, 1U);
  EXPECT_LE(r.hypotheses_tried, 1500U);
  EXPECT_TRUE(r.refined);
  EXPECT_FALSE(r.at_search_bound);
}

TEST_F(DcSacIntersection, SameSeedSameResult) {
  Xoshiro256ss a(42), b(42);
  const DcSacResult ra = runDcSac(points_, local_, predicted_, {5.0, 5.0, 0.2}, deterministicConfig(), a);
  const DcSacResult rb = runDcSac(points_, local_, predicted_, {5.0, 5.0, 0.2}, deterministicConfig(), b);
  EXPECT_EQ(ra.correction.x, rb.correction.x);
  EXPECT_EQ(ra.correction.y, rb.correction.y);
  EXPECT_EQ(ra.correction.yaw, rb.correction.yaw);
  EXPECT_EQ(ra.inliers, rb.inliers);
  EXPECT_EQ(ra.hypotheses_tried, rb.hypotheses_tried);
}

TEST_F(DcSacIntersection, CorrectionOutsideTheAreaIsNotReturned) {
  Xoshiro256ss rng(5);
  const SearchArea small{0.5, 0.5, 0.02};  // the true ΔT (1.2, -0.8) lies outside
  const DcSacResult r = runDcSac(points_, local_, predicted_, small, deterministicConfig(), rng);
  EXPECT_LE(std::abs(r.correction.x), 0.5);
  EXPECT_LE(std::abs(r.correction.y), 0.5);
  EXPECT_LE(std::abs(r.correction.yaw), 0.02);
}

TEST(DcSac, ZeroAreaIsExactlyNearestNeighbour) {
  const auto map = LaneMap::build(test::straightRoad(-50, 100));
  Xoshiro256ss det_rng(1);
  const Pose2 truth{10.0, 0.2, 0.0};
  const auto points = dalmr(test::detect(test::straightRoad(-50, 100), truth, 0.01, det_rng), *map);
  const Pose2 predicted{10.5, 0.1, 0.002};  // along-track 0.5 m off: invisible on this road
  LocalMap local;
  local.build(*map, predicted.translation(), 60.0, 1.0);
  Xoshiro256ss rng(9);
  const DcSacConfig cfg = deterministicConfig();
  const DcSacResult r = runDcSac(points, local, predicted, SearchArea{}, cfg, rng);
  EXPECT_EQ(r.correction.x, 0.0);
  EXPECT_EQ(r.correction.y, 0.0);
  EXPECT_EQ(r.correction.yaw, 0.0);
  EXPECT_EQ(r.hypotheses_tried, 1U);
  EXPECT_FALSE(r.refined);
  const std::vector<Association> nn =
      associateNearest(points, local, predicted, cfg.inlier_threshold_m, nullptr);
  ASSERT_EQ(r.associations.size(), nn.size());
  for (std::size_t k = 0; k < nn.size(); ++k) {
    EXPECT_EQ(r.associations[k].detection, nn[k].detection);
    EXPECT_EQ(r.associations[k].map_point, nn[k].map_point);
  }
  EXPECT_EQ(r.inliers, points.size());  // 0.1 m lateral error: everything inside τ = 0.3 m
  // Each landmark is the foot point on its line: y = ±1.75 exactly.
  for (const Association& a : r.associations) EXPECT_NEAR(std::abs(a.landmark.y()), 1.75, 1e-9);
}

TEST(DcSac, EmptyInputsGiveEmptyResults) {
  const auto map = LaneMap::build(test::straightRoad(0, 10));
  LocalMap local;
  local.build(*map, {1000.0, 1000.0}, 10.0, 1.0);  // far away: empty
  Xoshiro256ss rng(1);
  const DcSacResult r = runDcSac({}, local, Pose2{}, {5, 5, 0.2}, DcSacConfig{}, rng);
  EXPECT_EQ(r.inliers, 0U);
  EXPECT_TRUE(r.associations.empty());
}

}  // namespace
}  // namespace lanegeo::core
