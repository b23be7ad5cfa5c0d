#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "lanegeo/eval/drive_evaluation.hpp"
#include "lanegeo/eval/frame_log.hpp"
#include "lanegeo/eval/offline_runner.hpp"

namespace lanegeo::eval {
namespace {

// Ground truth = odometry: 11 poses along x at 1 m per 0.1 s.
std::vector<core::StampedPose> line() {
  std::vector<core::StampedPose> t;
  for (int i = 0; i <= 10; ++i) t.push_back({0.1 * i, {1.0 * i, 0.0, 0.0}});
  return t;
}

std::vector<io::DetectionFrame> framesAt(const std::vector<double>& stamps) {
  std::vector<io::DetectionFrame> frames;
  for (const double s : stamps) {
    io::DetectionFrame f;
    f.stamp = s;
    core::DetectedMarking m;
    m.points = {{5.0, 1.5}, {10.0, 1.5}};
    f.markings.push_back(m);
    frames.push_back(f);
  }
  return frames;
}

/// A "method" that moves the prior by `dx` metres east and reports its inputs.
FrameStep shiftStep(double dx) {
  return [dx](const core::Frame& f) {
    FrameRecord r;
    r.has_pose = true;
    r.pose = {f.prior.x + dx, f.prior.y, f.prior.yaw};
    r.detections = f.markings.size();
    r.state = "tracking";
    return r;
  };
}

TEST(OfflineRunner, GivesEachFrameThePriorInterpolatedAtItsOwnStamp) {
  const auto odo = line();
  const auto frames = framesAt({0.05, 0.25});
  std::vector<core::Frame> seen;
  const FrameStep record = [&](const core::Frame& f) {
    seen.push_back(f);
    return FrameRecord{};
  };
  const auto result = runOffline(odo, frameSourceOf(frames), record);
  ASSERT_EQ(seen.size(), 2U);
  EXPECT_NEAR(seen[0].prior.x, 0.5, 1e-12);
  EXPECT_NEAR(seen[1].prior.x, 2.5, 1e-12);
  EXPECT_EQ(seen[1].markings.size(), 1U);
  EXPECT_TRUE(result.estimate.empty());  // the step gave no pose
  EXPECT_EQ(result.frames.size(), 2U);
}

TEST(OfflineRunner, SkipsFramesOutsideTheOdometryWithAWarning) {
  const auto frames = framesAt({0.0, 0.5, 3.0});
  std::size_t last_progress = 0;
  const auto result = runOffline(line(), frameSourceOf(frames), shiftStep(0.0), {},
                                 [&](std::size_t n) { last_progress = n; });
  EXPECT_EQ(result.frames_read, 3U);
  EXPECT_EQ(result.frames_without_prior, 1U);
  ASSERT_EQ(result.warnings.size(), 1U);
  EXPECT_NE(result.warnings[0].find("3.000000"), std::string::npos) << result.warnings[0];
  EXPECT_EQ(result.estimate.size(), 2U);
  EXPECT_EQ(last_progress, 2U);
}

TEST(DriveEvaluation, ScoresOdometryAndEveryMethodIndependentlyOfThreads) {
  const auto gt = line();
  const auto odo = gt;
  const auto frames = framesAt({0.0, 0.1, 0.2, 0.3});
  DriveInput drive;
  drive.name = "line";
  drive.groundtruth = &gt;
  drive.odometry = &odo;
  drive.open_frames = [&] { return frameSourceOf(frames); };
  const StepFactory factory = [](const std::string& method) {
    if (method == "one") return shiftStep(1.0);
    if (method == "two") return shiftStep(2.0);
    throw std::invalid_argument("unknown method " + method);
  };
  for (const std::size_t threads : {1U, 2U, 3U}) {
    DriveEvaluationConfig cfg;
    cfg.threads = threads;
    const auto e = evaluateDrive(drive, {"two", "one"}, factory, cfg);
    EXPECT_NEAR(e.length_km, 0.010, 1e-12);
    EXPECT_NEAR(e.odometry_errors.ate_rmse_m, 0.0, 1e-12);
    ASSERT_EQ(e.methods.size(), 2U);
    EXPECT_EQ(e.methods[0].method, "two");
    EXPECT_NEAR(e.methods[0].errors.ate_rmse_m, 2.0, 1e-12);
    EXPECT_NEAR(e.methods[1].errors.ate_rmse_m, 1.0, 1e-12);
    EXPECT_NEAR(e.methods[1].errors.coverage, 4.0 / 11.0, 1e-12);
    const DatasetRow row = e.row();
    ASSERT_EQ(row.methods.size(), 3U);
    EXPECT_EQ(row.methods[0].method, "odometry");
    EXPECT_EQ(row.frames, 11U);
  }
  EXPECT_THROW(evaluateDrive(drive, {"one", "nope"}, factory), std::invalid_argument);
}

TEST(FrameLog, WritesOneCsvLinePerFrameUnderTheHeader) {
  FrameRecord r;
  r.stamp = 12.5;
  r.has_pose = true;
  r.pose = {1.0, 2.0, 0.5};
  r.pseudo_entropy = -0.25;
  r.search_area = {5.0, 5.0, 0.2};
  r.detections = 3;
  r.detection_points = 40;
  r.associations = 38;
  r.correction = {0.1, -0.2, 0.01};
  r.state = "tracking";
  r.processing_time_ms = 1.25;
  r.covariance << 0.0025, -0.0004, 1e-5,  //
      -0.0004, 0.09, 2e-5,                //
      1e-5, 2e-5, 3.0461741978670857e-06;  // yaw: (0.1 deg)²
  std::ostringstream os;
  writeFramesCsv(os, {r});
  const std::string text = os.str();
  const std::string header = text.substr(0, text.find('\n'));
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), 20);
  EXPECT_NE(header.find(",cov_xx,cov_xy,cov_yy,cov_yawyaw"), std::string::npos);
  EXPECT_EQ(text.substr(text.find('\n') + 1),
            "12.500000,1,1.0000,2.0000,0.500000,-0.250000,5.0000,5.0000,0.200000,3,40,38,"
            "0.1000,-0.2000,0.010000,\"tracking\",1.250,0.0025,-0.0004,0.09,3.0461742e-06\n");
}

TEST(FrameLog, CovarianceColumnsAreNanWithoutACovariance) {
  FrameRecord r;  // a step that reports no covariance
  std::ostringstream os;
  writeFramesCsvLine(os, r);
  const std::string line = os.str();
  EXPECT_EQ(line.substr(line.size() - 16), "nan,nan,nan,nan\n");
}

}  // namespace
}  // namespace lanegeo::eval
