#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "lanegeo/eval/trajectory_errors.hpp"

namespace lanegeo::eval {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<core::StampedPose> straightGroundTruth(int n) {
  std::vector<core::StampedPose> gt;
  for (int i = 0; i < n; ++i) gt.push_back({0.1 * i, {1.0 * i, 0.0, 0.0}});
  return gt;
}

TEST(TrajectoryErrors, HandComputedAteAndRpe) {
  // Position errors 5 (3-4-5), 0, 1 → ATE = sqrt((25 + 0 + 1) / 3).
  // Relative motions: est 0→1 = (−2, −4) vs gt (1, 0) → error (−3, −4), 5 m;
  //                   est 1→2 = (1, 1) vs gt (1, 0) → error (0, 1), 1 m. Mean 3 m.
  const auto gt = straightGroundTruth(3);
  const std::vector<core::StampedPose> est{
      {0.0, {3.0, 4.0, 0.0}}, {0.1, {1.0, 0.0, 0.0}}, {0.2, {2.0, 1.0, 0.0}}};
  const auto e = evaluateTrajectory(est, gt);
  EXPECT_NEAR(e.ate_rmse_m, std::sqrt(26.0 / 3.0), 1e-12);
  EXPECT_NEAR(e.ate_max_m, 5.0, 1e-12);
  EXPECT_EQ(e.rpe_pairs, 2U);
  EXPECT_NEAR(e.rpe_translation_mean_m, 3.0, 1e-12);
  EXPECT_NEAR(e.rpe_rotation_mean_deg, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(e.coverage, 1.0);
  ASSERT_EQ(e.frames.size(), 3U);
  EXPECT_TRUE(std::isnan(e.frames[0].rpe_translation_m));
  EXPECT_NEAR(e.frames[1].rpe_translation_m, 5.0, 1e-12);
}

TEST(TrajectoryErrors, RpeIsMeasuredInTheFrameOfTheMotionNotTheWorld) {
  // The estimate drives 1 m "forward" while facing north; the ground truth drives 1 m
  // east facing east. Same relative motion → RPE 0, but the positions differ: ATE = 1.
  const std::vector<core::StampedPose> gt{{0.0, {0, 0, 0}}, {0.1, {1, 0, 0}}};
  const std::vector<core::StampedPose> est{{0.0, {0, 0, kPi / 2}}, {0.1, {0, 1, kPi / 2}}};
  const auto e = evaluateTrajectory(est, gt);
  EXPECT_NEAR(e.rpe_translation_mean_m, 0.0, 1e-12);
  EXPECT_NEAR(e.rpe_rotation_mean_deg, 0.0, 1e-12);
  EXPECT_NEAR(e.ate_rmse_m, 1.0, 1e-12);  // sqrt((0 + 2) / 2)
}

TEST(TrajectoryErrors, RotationErrorInDegrees) {
  const std::vector<core::StampedPose> gt{{0.0, {0, 0, 0}}, {0.1, {1, 0, 0}}};
  const std::vector<core::StampedPose> est{{0.0, {0, 0, 0}}, {0.1, {1, 0, 0.1}}};
  const auto e = evaluateTrajectory(est, gt);
  EXPECT_NEAR(e.rpe_rotation_mean_deg, 0.1 * 180.0 / kPi, 1e-9);
  EXPECT_NEAR(e.rpe_translation_mean_m, 0.0, 1e-12);
}

TEST(TrajectoryErrors, MatchesByStampWithinToleranceAndReportsCoverage) {
  const auto gt = straightGroundTruth(4);  // 0.0 0.1 0.2 0.3
  // 0.1003 is within 5 ms of 0.1; 0.25 is 50 ms from both neighbours: unmatched.
  const std::vector<core::StampedPose> est{
      {0.0, {0, 0, 0}}, {0.1003, {1, 2, 0}}, {0.25, {9, 9, 0}}};
  const auto e = evaluateTrajectory(est, gt);
  EXPECT_EQ(e.matched_frames, 2U);
  EXPECT_EQ(e.groundtruth_frames, 4U);
  EXPECT_EQ(e.estimate_frames, 3U);
  EXPECT_DOUBLE_EQ(e.coverage, 0.5);
  EXPECT_NEAR(e.ate_rmse_m, std::sqrt(4.0 / 2.0), 1e-12);
  EXPECT_EQ(e.frames[1].groundtruth_index, 1U);

  MatchConfig loose;
  loose.max_stamp_difference_s = 0.06;
  EXPECT_EQ(evaluateTrajectory(est, gt, loose).matched_frames, 3U);
}

TEST(TrajectoryErrors, RpeOnlyBetweenConsecutiveMatchedEstimateFrames) {
  const auto gt = straightGroundTruth(4);
  // Estimate frame 1 has no ground truth: pairs (0,1) and (1,2) do not exist, (2,3) does.
  const std::vector<core::StampedPose> est{
      {0.0, {0, 0, 0}}, {0.15, {5, 5, 0}}, {0.2, {2, 0, 0}}, {0.3, {3.5, 0, 0}}};
  const auto e = evaluateTrajectory(est, gt);
  EXPECT_EQ(e.rpe_pairs, 1U);
  EXPECT_NEAR(e.rpe_translation_mean_m, 0.5, 1e-12);
}

TEST(TrajectoryErrors, EachGroundTruthPoseServesOneEstimate) {
  const auto gt = straightGroundTruth(2);
  const std::vector<core::StampedPose> est{{0.0, {0, 0, 0}}, {0.001, {7, 0, 0}}};
  const auto e = evaluateTrajectory(est, gt);
  EXPECT_EQ(e.matched_frames, 1U);
  EXPECT_NEAR(e.ate_rmse_m, 0.0, 1e-12);
}

TEST(TrajectoryErrors, EmptyEstimateHasNoFiguresAndZeroCoverage) {
  const auto e = evaluateTrajectory({}, straightGroundTruth(3));
  EXPECT_TRUE(std::isnan(e.ate_rmse_m));
  EXPECT_TRUE(std::isnan(e.rpe_translation_mean_m));
  EXPECT_DOUBLE_EQ(e.coverage, 0.0);
}

TEST(TrajectoryErrors, RejectsUnsortedOrNonFiniteInput) {
  const auto gt = straightGroundTruth(3);
  const std::vector<core::StampedPose> unsorted{{0.1, {0, 0, 0}}, {0.0, {0, 0, 0}}};
  EXPECT_THROW(evaluateTrajectory(unsorted, gt), std::invalid_argument);
  const std::vector<core::StampedPose> nan{{0.0, {std::nan(""), 0, 0}}};
  EXPECT_THROW(evaluateTrajectory(nan, gt), std::invalid_argument);
}

}  // namespace
}  // namespace lanegeo::eval
