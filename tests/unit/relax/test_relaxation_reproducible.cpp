// The convex_relaxation preset gives the same trajectory wherever the heap puts CSDP's
// arrays. With Debian's default BLAS (ATLAS: alignment-dependent kernels) the same drive
// gave two different trajectories in two processes, and in one process after other
// allocations; CSDP now calls the reference BLAS and LAPACK (lib/relax/CMakeLists.txt).
#include <gtest/gtest.h>

#include <cstddef>
#include <memory>
#include <vector>

#include "lanegeo/core/lane_map.hpp"
#include "lanegeo/core/localizer.hpp"
#include "lanegeo/relax/convex_relaxation.hpp"
#include "lanegeo/sim/scenarios.hpp"

namespace lanegeo::relax {
namespace {

std::vector<core::Pose2> runDrive(const sim::SimulatedDrive& d, const std::shared_ptr<const core::LaneMap>& map) {
  const core::LocalizerConfig config = core::presetConfig("convex_relaxation");
  core::Localizer loc(config, 1);
  attachSelectorIfNeeded(loc, config);
  loc.setMap(map);
  std::vector<core::Pose2> out;
  for (std::size_t i = 0; i < d.detections.size(); ++i) {
    core::Frame f;
    f.stamp = d.detections[i].stamp;
    f.prior = d.odometry[i].pose;
    f.markings = d.detections[i].markings;
    out.push_back(loc.process(f).pose);
  }
  return out;
}

TEST(ConvexRelaxationReproducible, TheSameDriveGivesTheSameTrajectoryInAnotherHeapLayout) {
  sim::ScenarioOptions options;
  options.length_km = 0.3;
  const sim::SimulatedDrive d = sim::simulateScenario("motorway-hd", 2, options);
  const auto map = core::LaneMap::build(d.map.markings);
  const std::vector<core::Pose2> first = runDrive(d, map);
  ASSERT_GT(first.size(), 100u);
  for (std::size_t shift = 1; shift <= 3; ++shift) {
    // Blocks held during the run move every later allocation by 16-byte steps.
    std::vector<std::unique_ptr<char[]>> pads;
    for (std::size_t k = 0; k < 200; ++k) pads.push_back(std::make_unique<char[]>(16 * shift + 24 * (k % 5)));
    const std::vector<core::Pose2> again = runDrive(d, map);
    ASSERT_EQ(again.size(), first.size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < first.size(); ++i)
      if (again[i].x != first[i].x || again[i].y != first[i].y || again[i].yaw != first[i].yaw) ++differing;
    EXPECT_EQ(differing, 0u) << "shift " << shift << ": " << differing << " of " << first.size()
                             << " poses differ";
  }
}

}  // namespace
}  // namespace lanegeo::relax
