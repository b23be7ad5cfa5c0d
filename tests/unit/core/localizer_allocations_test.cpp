// Heap allocations of Localizer::process(frame, estimate) (issue 13): the per-frame buffers
// (the Step, DA-LMR, pseudo-entropy, ends, submap, DC-SAC, the window's slots, the history,
// the Ψ window, the estimate's strings) keep their capacity between frames, so once they
// have grown to a drive's largest frame, tracking it allocates nothing. The drive is run
// twice through one Localizer (reset() between: the buffers stay); in the second pass no
// TRACKING frame may allocate. The global operator new of this executable counts (below).
#include <gtest/gtest.h>

#include "counting_new.hpp"

#include <vector>

#include "core_test_scenes.hpp"
#include "lanegeo/core/localizer.hpp"

namespace lanegeo::core {
namespace {

using test::line;

/// A two-lane road along x as aerial imagery draws it: solid edges at ±3.5 m, 3 m centre
/// dashes every 9 m (their ends become point-to-point landmarks), a stop line every 60 m.
std::vector<MapMarking> paintedRoad() {
  std::vector<MapMarking> m = {{1, MarkingType::Solid, line({-50.0, -3.5}, {450.0, -3.5}, 2.0)},
                               {2, MarkingType::Solid, line({-50.0, 3.5}, {450.0, 3.5}, 2.0)}};
  std::uint64_t id = 10;
  for (double x = -50.0; x + 3.0 <= 450.0; x += 9.0)
    m.push_back({id++, MarkingType::Dashed, line({x, 0.0}, {x + 3.0, 0.0}, 1.0)});
  for (double x = 0.0; x < 450.0; x += 60.0) m.push_back({id++, MarkingType::Solid, line({x, -3.3}, {x, -0.2}, 0.5)});
  return m;
}

/// 300 frames at 10 m/s in the right lane, the prior 1.5 m off; every 15th frame empty.
std::vector<Frame> drive(const std::vector<MapMarking>& map) {
  Xoshiro256ss rng(3);
  std::vector<Frame> frames;
  for (int k = 0; k < 300; ++k) {
    const Pose2 truth{1.0 * k, -1.75, 0.0};
    Frame f;
    f.stamp = 0.1 * k;
    f.prior = Pose2{truth.x + 1.0, truth.y - 1.1, 0.004};
    if (k % 15 != 14) f.markings = test::detect(map, truth, 0.05, rng);
    frames.push_back(std::move(f));
  }
  return frames;
}

TEST(LocalizerAllocations, ASecondPassOverTheSameDriveAllocatesNothing) {
  const std::vector<MapMarking> map = paintedRoad();
  const std::vector<Frame> frames = drive(map);
  Localizer loc(presetConfig("self_tuning_cov"), 1);
  loc.setMap(LaneMap::build(map, LaneMapConfig{}));
  Estimate e;
  std::size_t first_pass = 0, tracking = 0;
  for (const Frame& f : frames) {
    const std::size_t before = counting::allocations();
    loc.process(f, e);
    first_pass += counting::allocations() - before;
  }
  EXPECT_EQ(e.state, TrackingState::Tracking);
  EXPECT_GT(first_pass, 0U);  // the buffers grew in the first pass: the counter counts
  loc.reset();
  // The track's start is not steady state: the first frame re-acquires over the submap,
  // which builds its hypotheses anew, and describes the state in its reason.
  std::vector<std::size_t> allocating_steady, allocating_other;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const std::size_t before = counting::allocations();
    loc.process(frames[k], e);
    const bool allocated = counting::allocations() != before;
    // Steady state as lanegeo_bench_core counts it: TRACKING, no re-acquisition scan.
    if (e.state == TrackingState::Tracking && e.counts.reacquisition_hypotheses == 0) {
      ++tracking;
      if (allocated) allocating_steady.push_back(k);
    } else if (allocated) {
      allocating_other.push_back(k);
    }
    ASSERT_TRUE(e.pose.isFinite());
  }
  EXPECT_GT(tracking, 290U);
  EXPECT_TRUE(allocating_steady.empty()) << allocating_steady.size() << " tracking frames allocated, the first "
                                           << allocating_steady.front();
  EXPECT_LE(allocating_other.size(), 1U);
}

}  // namespace
}  // namespace lanegeo::core
