// frames.csv carries the covariance the service publishes: FrameRecord::covariance is
// core::Estimate::covariance (the matrix ServiceNode::publishPose hands to dds::toPoseMsg),
// frame by frame, and the cov_* columns print it.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "lanegeo/core/lane_map.hpp"
#include "lanegeo/core/localizer.hpp"
#include "lanegeo/eval/frame_log.hpp"
#include "lanegeo/eval/localizer_step.hpp"
#include "lanegeo/eval/offline_runner.hpp"
#include "lanegeo/sim/scenarios.hpp"

namespace lanegeo::eval {
namespace {

/// The last four comma-separated fields of a frames.csv line: cov_xx, cov_xy, cov_yy,
/// cov_yawyaw.
std::vector<double> covarianceColumns(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream ss(line);
  for (std::string f; std::getline(ss, f, ',');) fields.push_back(f);
  std::vector<double> out;
  for (std::size_t i = fields.size() - 4; i < fields.size(); ++i) out.push_back(std::stod(fields[i]));
  return out;
}

TEST(FrameCovariance, FramesCsvColumnsAreTheEstimatesCovariance) {
  // The method run directly (LocalizerSteps::make wraps the same calls): every Estimate's
  // covariance, the one the service publishes, must come out as the record's and the CSV's.
  const sim::SimulatedDrive drive = sim::simulateScenario("rural", 7);
  const core::LocalizerConfig config = core::presetConfig("self_tuning_cov");
  core::Localizer localizer(config, 1);
  localizer.setMap(core::LaneMap::build(drive.map.markings, config.map));
  std::size_t checked = 0, with_pose = 0;
  for (std::size_t i = 0; i < drive.detections.size() && checked < 150; ++i) {
    core::Frame frame;
    if (!buildFrame(drive.detections[i], drive.odometry, {}, frame)) continue;
    const core::Estimate e = localizer.process(frame);
    const FrameRecord r = toFrameRecord(e);
    EXPECT_TRUE(r.covariance == e.covariance) << "frame " << i;  // bit for bit
    std::ostringstream os;
    writeFramesCsvLine(os, r);
    const std::vector<double> cols = covarianceColumns(os.str());
    const double c[4] = {e.covariance(0, 0), e.covariance(0, 1), e.covariance(1, 1), e.covariance(2, 2)};
    for (std::size_t k = 0; k < 4; ++k)  // printed with 9 significant digits
      EXPECT_NEAR(cols[k], c[k], 1e-8 * std::abs(c[k])) << "frame " << i << " column " << k;
    with_pose += r.has_pose ? 1 : 0;
    ++checked;
  }
  EXPECT_EQ(checked, 150U);
  EXPECT_GT(with_pose, 140U);
}

TEST(FrameCovariance, TheOfflineRunKeepsOneCovariancePerPose) {
  const sim::SimulatedDrive drive = sim::simulateScenario("rural", 7);
  const LocalizerSteps steps(drive.map.markings);
  const OfflineRunResult run =
      runOffline(drive.odometry, frameSourceOf(drive.detections), steps.make("self_tuning_cov"));
  ASSERT_EQ(run.estimate_covariance.size(), run.estimate.size());
  std::size_t k = 0;
  for (const FrameRecord& r : run.frames) {
    if (!r.has_pose) continue;
    EXPECT_TRUE(run.estimate_covariance[k] == r.covariance);
    EXPECT_TRUE(r.covariance.allFinite());
    ++k;
  }
  EXPECT_EQ(k, run.estimate.size());
}

}  // namespace
}  // namespace lanegeo::eval
