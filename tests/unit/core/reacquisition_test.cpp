#include "lanegeo/core/reacquisition.hpp"

#include <gtest/gtest.h>


#include "core_test_scenes.hpp"
#include "lanegeo/core/da_lmr.hpp"
#include "lanegeo/core/detection_history.hpp"

namespace lanegeo::core {
namespace {

using test::line;

/// Detections of `map` seen from the true poses (world), stacked into the frame of the
/// last pose (the vehicle's current frame) as DA-LMR points.
std::vector<DalmrPoint> stackedView(const std::vector<MapMarking>& map, const std::vector<Pose2>& poses,
                                    double max_abs_y = 12.0) {
  Xoshiro256ss rng(5);
  std::vector<DalmrPoint> out;
  const Pose2 now_inv = poses.back().inverse();
  std::uint32_t idx = 0;
  for (const Pose2& p : poses) {
    const Pose2 rel = now_inv.compose(p);
    for (const DetectedMarking& d : test::detect(map, p, 0.05, rng, 30.0, max_abs_y)) {
      Polyline2 moved;
      for (const Eigen::Vector2d& q : d.points) moved.push_back(rel.transform(q));
      const std::vector<DalmrPoint> pts = dalmrPoints(moved, idx++, DalmrConfig{}, 1000, d.type);
      out.insert(out.end(), pts.begin(), pts.end());
    }
  }
  return out;
}

std::vector<Pose2> drive(double x_from, double x_to, double step) {
  std::vector<Pose2> poses;
  for (double x = x_from; x <= x_to + 1e-9; x += step) poses.push_back({x, 0.0, 0.0});
  return poses;
}

/// A rural road as an HD map draws it: edge lines and the centre line each one polyline.
std::vector<MapMarking> hdRuralRoad() {
  return {{1, MarkingType::Solid, line({-300, -3.5}, {300, -3.5}, 5.0)},
          {2, MarkingType::Dashed, line({-300, 0.0}, {300, 0.0}, 5.0)},
          {3, MarkingType::Solid, line({-300, 3.5}, {300, 3.5}, 5.0)}};
}

TEST(Reacquisition, TwoLanesOffOnAStraightRoadCorrectsAcrossAndKeepsAlong) {
  const std::vector<MapMarking> markings = hdRuralRoad();
  const LaneMap map(markings);
  const std::vector<Pose2> truth = drive(-30.0, 0.0, 1.5);
  const std::vector<DalmrPoint> pts = stackedView(markings, truth);
  // The prior is 7 m (two lanes) off across the road and 3 m along it, 0.05 rad in yaw.
  const Pose2 predicted{3.0, 7.0, 0.05};
  DistanceField field;
  const ReacquisitionResult r = reacquire(pts, map, predicted, 10.0, ReacquisitionConfig{}, field);
  ASSERT_TRUE(r.accepted) << r.reason;
  EXPECT_TRUE(r.along_track_free);  // nothing along a straight HD road says where we are
  const Pose2 est = predicted.compose(r.correction);
  EXPECT_NEAR(est.y, 0.0, 0.10);
  EXPECT_NEAR(est.yaw, 0.0, 0.01);
  EXPECT_NEAR(est.x, 3.0, 0.6);  // along-track kept at the prediction (± one coarse step)
  EXPECT_LT(r.best_score, 0.3);
}

TEST(Reacquisition, JunctionIsUnambiguous) {
  const std::vector<MapMarking> markings = test::intersection();
  const LaneMap map(markings);
  std::vector<Pose2> truth;
  for (double x = -40.0; x <= -22.0 + 1e-9; x += 2.0) truth.push_back({x, -2.5, 0.0});
  const std::vector<DalmrPoint> pts = stackedView(markings, truth);
  const Pose2 actual = truth.back();
  const Pose2 predicted = actual.compose(Pose2{4.0, -6.0, 0.1});
  DistanceField field;
  const ReacquisitionResult r = reacquire(pts, map, predicted, 10.0, ReacquisitionConfig{}, field);
  ASSERT_TRUE(r.accepted) << r.reason;
  EXPECT_FALSE(r.along_track_free) << r.seeds << " seeds";
  const Pose2 est = predicted.compose(r.correction);
  EXPECT_NEAR(est.x, actual.x, 0.15);
  EXPECT_NEAR(est.y, actual.y, 0.15);
  EXPECT_NEAR(est.yaw, actual.yaw, 0.01);
  EXPECT_GT(r.hypotheses, 1000U);
}

TEST(Reacquisition, IdenticalLanesAreRejectedAsAmbiguous) {
  // Eight identical solid lines 3.5 m apart; the detector sees only the two nearest, so
  // every lane fits equally well: a shift by one lane must not be accepted.
  std::vector<MapMarking> markings;
  for (int k = 0; k < 8; ++k)
    markings.push_back({static_cast<std::uint64_t>(k + 1), MarkingType::Solid,
                        line({-300, -12.25 + 3.5 * k}, {300, -12.25 + 3.5 * k}, 5.0)});
  const LaneMap map(markings);
  const std::vector<DalmrPoint> pts = stackedView(markings, drive(-30.0, 0.0, 1.5), 2.5);
  DistanceField field;
  const ReacquisitionResult r = reacquire(pts, map, Pose2{0.0, 2.0, 0.0}, 10.0, ReacquisitionConfig{}, field);
  EXPECT_FALSE(r.accepted);
  EXPECT_NE(r.reason.find("ambiguous"), std::string::npos) << r.reason;
}

TEST(Reacquisition, ARowOfLanesAcrossTheRoadIsAmbiguousNotARidge) {
  // Eight lane lines 3.5 m apart, each one 6 m piece at the same place along the road (a
  // row of dashes side by side): along the road the pieces fix the position, across it
  // every lane fits alike. The near-best hypotheses lie on one line across the road; that
  // is not an unobserved along-track position, and the member nearest the prior (one lane
  // off, where the prior is) must not be taken.
  std::vector<MapMarking> markings;
  for (int k = 0; k < 8; ++k)
    markings.push_back({static_cast<std::uint64_t>(k + 1), MarkingType::Dashed,
                        line({4.0, -12.25 + 3.5 * k}, {10.0, -12.25 + 3.5 * k}, 1.0)});
  const LaneMap map(markings);
  const std::vector<DalmrPoint> pts = stackedView(markings, drive(-4.0, 0.0, 1.0), 2.5);
  ASSERT_GE(pts.size(), ReacquisitionConfig{}.min_points);
  DistanceField field;
  const Pose2 predicted{0.0, 3.5, 0.0};  // one lane off
  // distinct_m 2 m: the 6 m pieces fit within the margin up to ±1.5 m along the road, and
  // the row must stay one line for the ridge test to be reached.
  ReacquisitionConfig c;
  c.distinct_m = 2.0;
  ReacquisitionResult r = reacquire(pts, map, predicted, 10.0, c, field);
  EXPECT_FALSE(r.accepted) << "accepted y = " << predicted.compose(r.correction).y;
  EXPECT_NE(r.reason.find("across the road"), std::string::npos) << r.reason;
  // With the test off (any line counts as a ridge) the row's member nearest the prior is
  // taken: the lane the prior is in, 3.5 m off. This is what the test prevents.
  ReacquisitionConfig any_line = c;
  any_line.ridge_max_angle_rad = 1.5708;
  r = reacquire(pts, map, predicted, 10.0, any_line, field);
  ASSERT_TRUE(r.accepted) << r.reason;
  EXPECT_TRUE(r.along_track_free);
  EXPECT_NEAR(predicted.compose(r.correction).y, 3.5, 0.2);
  c.ridge_max_angle_rad = 0.0;
  EXPECT_THROW(validateReacquisitionConfig(c), std::invalid_argument);
}

TEST(Reacquisition, TooFewPointsOrNoMatchAreRejected) {
  const std::vector<MapMarking> markings = hdRuralRoad();
  const LaneMap map(markings);
  std::vector<DalmrPoint> pts = stackedView(markings, drive(0.0, 0.0, 1.0));
  pts.resize(10);
  DistanceField field;
  ReacquisitionResult r = reacquire(pts, map, Pose2{}, 10.0, ReacquisitionConfig{}, field);
  EXPECT_FALSE(r.accepted);
  EXPECT_NE(r.reason.find("too few"), std::string::npos);
  // The same road seen 40 m off the map: nothing matches.
  pts = stackedView(markings, drive(-30.0, 0.0, 1.5));
  r = reacquire(pts, map, Pose2{0.0, 40.0, 0.0}, 10.0, ReacquisitionConfig{}, field);
  EXPECT_FALSE(r.accepted);
  EXPECT_NE(r.reason.find("matches too little"), std::string::npos) << r.reason;
}

TEST(Reacquisition, GridStaysWithinMaxHypotheses) {
  const std::vector<MapMarking> markings = test::intersection();
  const LaneMap map(markings);
  const std::vector<DalmrPoint> pts = stackedView(markings, drive(-40.0, -22.0, 2.0));
  ReacquisitionConfig c;
  c.max_hypotheses = 5000;
  DistanceField field;
  const ReacquisitionResult r = reacquire(pts, map, Pose2{-22.0, 0.0, 0.0}, 12.0, c, field);
  // Level 1 (every other cell of a lattice of ≤ 5000), level 2 (27 cells around each of at
  // most max_seeds seeds), the fine scan (9 yaws × (2·ceil(step / 0.1) + 1)², the step at
  // most 0.5 · 1.25^k; here the lattice is coarsened to 1.25 m: 9 · 27²).
  EXPECT_LE(r.hypotheses, 5000U / 4U + 27U * c.max_seeds + 9U * 27U * 27U);
  EXPECT_GT(r.hypotheses, 500U);
}

TEST(DetectionHistory, StacksThroughTheEstimatesAndClearsOnAPriorJump) {
  DetectionHistory h;
  DalmrPoint p;
  p.position = {10.0, 1.0};
  p.tangent = {1.0, 0.0};
  h.push(0.0, Pose2{0.0, 0.0, 0.0}, Pose2{100.0, 50.0, 0.0}, {p});
  h.push(0.1, Pose2{1.0, 0.0, 0.0}, Pose2{101.0, 50.0, 0.0}, {});
  // Seen from a current pose 5 m further on and turned by 90°, the point (110, 51) lies at
  // (1, -5) in the current frame: x = (51 - 50), y = -(110 - 105).
  const std::vector<DalmrPoint> s = h.stacked(Pose2{105.0, 50.0, test::kPi / 2}, 10);
  ASSERT_EQ(s.size(), 1U);
  EXPECT_NEAR(s[0].position.x(), 1.0, 1e-12);
  EXPECT_NEAR(s[0].position.y(), -5.0, 1e-12);
  EXPECT_NEAR(s[0].tangent.y(), -1.0, 1e-12);
  h.applyCorrection(Pose2{0.0, 2.0, 0.0});  // the track moved 2 m north
  EXPECT_NEAR(h.stacked(Pose2{105.0, 50.0, test::kPi / 2}, 10)[0].position.x(), 3.0, 1e-12);
  EXPECT_EQ(h.frames(), 2U);
  EXPECT_TRUE(h.isPriorJump(Pose2{11.0, 0.0, 0.0}));  // 10 m in one frame > 8 m
  h.push(0.2, Pose2{11.0, 0.0, 0.0}, Pose2{111.0, 50.0, 0.0}, {p});
  EXPECT_EQ(h.frames(), 1U);
}

TEST(DetectionHistory, KeepsAWindowInTimeAndFrames) {
  DetectionHistoryConfig c;
  c.window_s = 1.0;
  c.max_frames = 5;
  DetectionHistory h(c);
  for (int k = 0; k < 20; ++k) h.push(0.1 * k, Pose2{0.5 * k, 0.0, 0.0}, Pose2{0.5 * k, 0.0, 0.0}, {});
  EXPECT_EQ(h.frames(), 5U);
  DetectionHistory t(DetectionHistoryConfig{});
  for (int k = 0; k < 40; ++k) t.push(0.25 * k, Pose2{0.5 * k, 0.0, 0.0}, Pose2{0.5 * k, 0.0, 0.0}, {});
  EXPECT_EQ(t.frames(), 13U);  // 3 s at 4 Hz, both ends included
}

}  // namespace
}  // namespace lanegeo::core
