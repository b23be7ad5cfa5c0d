// Named scenarios: lengths, stream consistency, odometry ATE like the paper's, determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "lanegeo/sim/detection_model.hpp"
#include "lanegeo/sim/network_generator.hpp"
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

Eigen::Vector2d pointAtArcLength(const core::Polyline2& line, double s) {
  for (std::size_t k = 1; k < line.size(); ++k) {
    const double seg = (line[k] - line[k - 1]).norm();
    if (s <= seg) return line[k - 1] + (line[k] - line[k - 1]) * (seg > 0.0 ? s / seg : 0.0);
    s -= seg;
  }
  return line.back();
}

double polylineLength(const core::Polyline2& line) {
  double l = 0.0;
  for (std::size_t k = 1; k < line.size(); ++k) l += (line[k] - line[k - 1]).norm();
  return l;
}

TEST(Scenarios, MapDrawsThePaintedDashesTheDetectionsShow) {
  const ScenarioSetup setup = scenarioSetup("rural");
  ASSERT_TRUE(setup.network.map_painted_dashes);  // the default
  // The same network and seed as simulateScenario: Dashed lines drawn continuous there.
  const GeneratedNetwork net = buildNetwork(setup.network, kDefaultScenarioSeed);
  const SimulatedDrive d = simulateScenario("rural", kDefaultScenarioSeed);
  double continuous_m = 0.0, painted_m = 0.0;
  std::size_t continuous_lines = 0, non_dashed = 0;
  double dash_m = 0.0, period_m = 0.0;
  for (const auto& m : net.map.markings) {
    if (m.type != core::MarkingType::Dashed) {
      ++non_dashed;
      continue;
    }
    const DashPattern& dp = net.dash_patterns.forMarking(m.id);
    if (continuous_lines++ == 0) {
      dash_m = dp.dash_length_m;
      period_m = dp.period_m();
    }
    ASSERT_EQ(dp.dash_length_m, dash_m);  // one pattern on the rural road (6 m / 12 m)
    continuous_m += polylineLength(m.points);
  }
  ASSERT_GT(continuous_lines, 0U);
  std::vector<double> lengths;
  std::size_t kept = 0;
  for (const auto& m : d.map.markings) {
    if (m.type != core::MarkingType::Dashed) {
      ++kept;
      continue;
    }
    lengths.push_back(polylineLength(m.points));
    EXPECT_LE(lengths.back(), dash_m + 1e-6);
    painted_m += lengths.back();
  }
  EXPECT_EQ(kept, non_dashed);
  // 0.7 km of 18 m periods: many dashes, most of them whole: median = the dash length.
  ASSERT_GT(lengths.size(), 20U * continuous_lines);
  std::nth_element(lengths.begin(), lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 2), lengths.end());
  EXPECT_NEAR(lengths[lengths.size() / 2], dash_m, 1e-6);
  // Painted share dash / period of each line, within one dash per line end.
  EXPECT_NEAR(painted_m, continuous_m * dash_m / period_m, 2.0 * dash_m * static_cast<double>(continuous_lines));

  // The noise-free dashes in view along the drive (same map, patterns, config and seed as
  // the drive's detector) are painted dashes of the scenario map, end for end.
  const DetectionNoiseConfig& view = setup.drive.noise.detections;
  const DetectionSimulator detector(net.map, net.dash_patterns, view, kDefaultScenarioSeed);
  std::size_t whole = 0;
  for (std::size_t i = 0; i < d.groundtruth.size(); i += 20) {
    const core::Pose2& pose = d.groundtruth[i].pose;
    for (const VisiblePiece& v : detector.visiblePieces(pose)) {
      const core::MapMarking& m = net.map.markings[v.marking_index];
      if (m.type != core::MarkingType::Dashed || v.s_end_m - v.s_begin_m < view.min_piece_length_m) continue;
      const Eigen::Vector2d b = pointAtArcLength(m.points, v.s_begin_m), e = pointAtArcLength(m.points, v.s_end_m);
      const auto inView = [&](const Eigen::Vector2d& w) {
        const Eigen::Vector2d p = pose.inverse().transform(w);
        return p.x() > view.min_x_m + 1e-6 && p.x() < view.max_x_m - 1e-6 && std::abs(p.y()) < view.max_abs_y_m - 1e-6;
      };
      if (!inView(b) || !inView(e)) continue;  // cut by the view
      bool found = false;
      for (const auto& pm : d.map.markings) {
        found = found || (pm.type == core::MarkingType::Dashed && (pm.points.front() - b).norm() < 1e-6 &&
                          (pm.points.back() - e).norm() < 1e-6);
      }
      EXPECT_TRUE(found) << "frame " << i << " marking " << m.id << " [" << v.s_begin_m << ", " << v.s_end_m << "]";
      ++whole;
    }
  }
  EXPECT_GT(whole, 10U);
}

}  // namespace
}  // namespace lanegeo::sim
