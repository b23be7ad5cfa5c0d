// Named scenarios: lengths, stream consistency, odometry ATE like the paper's, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "lanegeo/sim/odometry_model.hpp"
#include "lanegeo/sim/scenarios.hpp"

namespace lanegeo::sim {
namespace {

TEST(Scenarios, NamesAndUnknownName) {
  EXPECT_EQ(scenarioNames(), (std::vector<std::string>{"town-rural", "urban", "rural", "motorway"}));
  try {
    simulateScenario("highway", 1);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    for (const auto& n : scenarioNames()) EXPECT_NE(msg.find(n), std::string::npos) << msg;
    EXPECT_NE(msg.find("highway"), std::string::npos);
  }
}

class ScenarioRun : public ::testing::TestWithParam<std::pair<const char*, double>> {};

TEST_P(ScenarioRun, LengthStreamsAndOdometryAte) {
  const auto [name, length_m] = GetParam();
  const SimulatedDrive d = simulateScenario(name, kDefaultScenarioSeed);
  EXPECT_EQ(d.name, name);
  EXPECT_FALSE(d.stopped_early);
  EXPECT_DOUBLE_EQ(d.driven_length_m, length_m);
  ASSERT_GT(d.groundtruth.size(), 100U);
  ASSERT_EQ(d.odometry.size(), d.groundtruth.size());
  ASSERT_EQ(d.detections.size(), d.groundtruth.size());
  for (std::size_t i = 0; i < d.groundtruth.size(); ++i) {
    ASSERT_EQ(d.odometry[i].stamp, d.groundtruth[i].stamp);
    ASSERT_EQ(d.detections[i].stamp, d.groundtruth[i].stamp);
    if (i > 0) {
      ASSERT_NEAR(d.groundtruth[i].stamp - d.groundtruth[i - 1].stamp, 0.1, 1e-6);
    }
  }
  // The paper's odometry: 2.6 - 3.4 m ATE; ours: sqrt(2) 2.5 m = 3.5 m expected.
  const double ate = positionRmse(d.groundtruth, d.odometry);
  EXPECT_GE(ate, 2.0) << name;
  EXPECT_LE(ate, 4.0) << name;
  // About 5 % of the frames are empty; the others see markings.
  std::size_t empty = 0;
  for (const auto& f : d.detections) empty += f.markings.empty() ? 1 : 0;
  EXPECT_NEAR(static_cast<double>(empty) / static_cast<double>(d.detections.size()), 0.05, 0.02);
}

INSTANTIATE_TEST_SUITE_P(All, ScenarioRun,
                         ::testing::Values(std::make_pair("town-rural", 7000.0), std::make_pair("urban", 6000.0),
                                           std::make_pair("rural", 700.0), std::make_pair("motorway", 5000.0)),
                         [](const auto& param_info) {
                           std::string n = param_info.param.first;
                           n.erase(std::remove(n.begin(), n.end(), '-'), n.end());
                           return n;
                         });

bool samePoses(const std::vector<core::StampedPose>& a, const std::vector<core::StampedPose>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::memcmp(&a[i].stamp, &b[i].stamp, sizeof(double)) != 0 || a[i].pose.x != b[i].pose.x ||
        a[i].pose.y != b[i].pose.y || a[i].pose.yaw != b[i].pose.yaw) {
      return false;
    }
  }
  return true;
}

TEST(Scenarios, SameSeedIsBitIdenticalOtherSeedIsNot) {
  const SimulatedDrive a = simulateScenario("town-rural", 7), b = simulateScenario("town-rural", 7);
  EXPECT_TRUE(samePoses(a.groundtruth, b.groundtruth));
  EXPECT_TRUE(samePoses(a.odometry, b.odometry));
  ASSERT_EQ(a.detections.size(), b.detections.size());
  for (std::size_t i = 0; i < a.detections.size(); ++i) {
    ASSERT_EQ(a.detections[i].markings.size(), b.detections[i].markings.size());
    for (std::size_t k = 0; k < a.detections[i].markings.size(); ++k) {
      const auto& ma = a.detections[i].markings[k];
      const auto& mb = b.detections[i].markings[k];
      ASSERT_EQ(ma.type, mb.type);
      ASSERT_EQ(ma.confidence, mb.confidence);
      ASSERT_EQ(ma.points.size(), mb.points.size());
      for (std::size_t p = 0; p < ma.points.size(); ++p) ASSERT_EQ(ma.points[p], mb.points[p]);
    }
  }
  ASSERT_EQ(a.map.markings.size(), b.map.markings.size());
  const SimulatedDrive c = simulateScenario("town-rural", 8);
  EXPECT_FALSE(samePoses(a.odometry, c.odometry));
}

TEST(Scenarios, OdometryAteOverManySeedsAveragesTheModelsExpectation) {
  // E[ATE^2] = 2 sigma^2 = 12.5 m^2 (+0.02 local); 40 odometry draws over one drive's truth.
  const SimulatedDrive d = simulateScenario("town-rural", kDefaultScenarioSeed);
  double sum_sq = 0.0;
  for (std::uint64_t seed = 100; seed < 140; ++seed) {
    Rng rng = makeRng(seed, RngStream::Odometry);
    sum_sq += std::pow(positionRmse(d.groundtruth, simulateOdometry(d.groundtruth, OdometryNoiseConfig{}, rng)), 2);
  }
  EXPECT_NEAR(sum_sq / 40.0, 12.5, 0.2 * 12.5);
}

TEST(Scenarios, GroundTruthFollowsLaneCentresAtRealisticSpeeds) {
  const SimulatedDrive d = simulateScenario("urban", kDefaultScenarioSeed);
  double worst = 0.0;
  for (std::size_t i = 0; i < d.groundtruth.size(); i += 25) {
    const Eigen::Vector2d p = d.groundtruth[i].pose.translation();
    double best = 1e9;
    for (const auto& lane : d.map.lanes) {
      for (std::size_t k = 0; k + 1 < lane.centre.size(); ++k) {
        const Eigen::Vector2d a = lane.centre[k], ab = lane.centre[k + 1] - a;
        const double t = std::clamp((p - a).dot(ab) / std::max(1e-12, ab.squaredNorm()), 0.0, 1.0);
        best = std::min(best, (a + t * ab - p).norm());
      }
    }
    worst = std::max(worst, best);
  }
  EXPECT_LT(worst, 0.25);  // smoothing of lane-to-lane joins only
  double vmax = 0.0;
  for (std::size_t i = 1; i < d.groundtruth.size(); ++i) {
    vmax = std::max(vmax, (d.groundtruth[i].pose.translation() - d.groundtruth[i - 1].pose.translation()).norm() / 0.1);
  }
  EXPECT_LE(vmax, 50.0 / 3.6 + 0.05);
  EXPECT_GE(vmax, 40.0 / 3.6);
}

}  // namespace
}  // namespace lanegeo::sim
