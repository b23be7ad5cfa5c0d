#include "lanegeo/core/tracking_state.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace lanegeo::core {
namespace {

using Q = FrameQuality;

StateConfig small() {
  StateConfig c;
  c.init_frames = 2;
  c.init_fallback_frames = 4;
  c.degrade_after_frames = 2;
  c.lost_after_frames = 4;
  c.recover_after_frames = 2;
  return c;
}

TrackingState feed(TrackingStateMachine& m, Q q, int n, bool reacq_used = false) {
  for (int i = 0; i < n; ++i) m.update(q, false, reacq_used);
  return m.state();
}

TEST(TrackingState, InitializingToTrackingAfterInitFramesWithoutReacquisition) {
  TrackingStateMachine m(small());
  EXPECT_EQ(m.state(), TrackingState::Initializing);
  EXPECT_EQ(m.update(Q::Good, false, false), TrackingState::Initializing);
  EXPECT_EQ(m.update(Q::Good, false, false), TrackingState::Tracking);
}

TEST(TrackingState, InitializingWaitsForReacquisitionOrFallback) {
  TrackingStateMachine m(small());
  EXPECT_EQ(feed(m, Q::Good, 3, true), TrackingState::Initializing);  // 3 < fallback 4
  EXPECT_EQ(m.update(Q::Good, false, true), TrackingState::Tracking);   // fallback reached
  TrackingStateMachine r(small());
  EXPECT_EQ(r.update(Q::Good, true, true), TrackingState::Tracking);    // re-acquired at once
}

TEST(TrackingState, NeutralFramesChangeNothing) {
  TrackingStateMachine m(small());
  feed(m, Q::Good, 2);
  feed(m, Q::Bad, 1);
  EXPECT_EQ(feed(m, Q::Neutral, 10), TrackingState::Tracking);
  EXPECT_EQ(m.badRun(), 1U);  // a neutral frame neither breaks nor extends the bad run
  EXPECT_EQ(m.update(Q::Bad, false, false), TrackingState::Degraded);
}

TEST(TrackingState, TrackingDegradedLostAndRecovery) {
  TrackingStateMachine m(small());
  feed(m, Q::Good, 2);
  EXPECT_EQ(m.update(Q::Bad, false, false), TrackingState::Tracking);
  EXPECT_EQ(m.update(Q::Bad, false, false), TrackingState::Degraded);  // degrade_after 2
  EXPECT_EQ(m.update(Q::Bad, false, false), TrackingState::Degraded);
  EXPECT_EQ(m.update(Q::Bad, false, false), TrackingState::Lost);      // lost_after 4
  EXPECT_EQ(m.framesInDoubt(), 3U);
  EXPECT_EQ(m.update(Q::Good, false, false), TrackingState::Lost);     // 1 < recover 2
  EXPECT_EQ(m.update(Q::Good, false, false), TrackingState::Tracking);
  EXPECT_EQ(m.framesInDoubt(), 0U);
}

TEST(TrackingState, DegradedRecoversWithoutGoingLost) {
  TrackingStateMachine m(small());
  feed(m, Q::Good, 2);
  EXPECT_EQ(feed(m, Q::Bad, 2), TrackingState::Degraded);
  EXPECT_EQ(m.update(Q::Good, false, false), TrackingState::Degraded);
  EXPECT_EQ(m.update(Q::Bad, false, false), TrackingState::Degraded);  // the good run broke
  EXPECT_EQ(feed(m, Q::Good, 2), TrackingState::Tracking);
}

TEST(TrackingState, ReacquisitionEndsLostAndResetsTheBadRun) {
  TrackingStateMachine m(small());
  feed(m, Q::Good, 2);
  EXPECT_EQ(feed(m, Q::Bad, 6), TrackingState::Lost);
  EXPECT_EQ(m.update(Q::Bad, true, true), TrackingState::Tracking);  // even on a bad frame
  EXPECT_EQ(m.badRun(), 0U);
  EXPECT_EQ(m.update(Q::Bad, false, true), TrackingState::Tracking);
}

TEST(TrackingState, InitializingCanDegrade) {
  TrackingStateMachine m(small());
  EXPECT_EQ(feed(m, Q::Bad, 2), TrackingState::Degraded);
  EXPECT_EQ(feed(m, Q::Good, 2), TrackingState::Tracking);  // recovery rule
}

TEST(TrackingState, ResetReturnsToInitializing) {
  TrackingStateMachine m(small());
  feed(m, Q::Good, 2);
  m.reset();
  EXPECT_EQ(m.state(), TrackingState::Initializing);
  EXPECT_EQ(m.goodTotal(), 0U);
}

TEST(TrackingState, DescribeNamesTheState) {
  TrackingStateMachine m(small());
  EXPECT_NE(m.describe().find("INITIALIZING"), std::string::npos);
  feed(m, Q::Good, 2);
  EXPECT_EQ(m.describe(), "");
  feed(m, Q::Bad, 4);
  EXPECT_NE(m.describe().find("LOST after 4 bad frames"), std::string::npos);
}

TEST(EnoughAssociations, AbsoluteOrShareWithFloor) {
  StateConfig c;  // 15, 0.4, floor 6
  EXPECT_TRUE(enoughAssociations(15, 100, c));   // the absolute minimum always suffices
  EXPECT_FALSE(enoughAssociations(14, 100, c));  // 14 < 0.4 · 100
  EXPECT_TRUE(enoughAssociations(12, 12, c));    // a sparse frame fully associated
  EXPECT_TRUE(enoughAssociations(12, 22, c));    // 12 ≥ 0.4 · 22 = 8.8 (one false positive of 10 points)
  EXPECT_TRUE(enoughAssociations(7, 17, c));     // 7 ≥ 6.8
  EXPECT_FALSE(enoughAssociations(6, 16, c));    // 6 < 6.4
  EXPECT_FALSE(enoughAssociations(5, 5, c));     // below the floor of 6
}

TEST(StateConfigValidation, NamesTheField) {
  const auto message = [](StateConfig c) {
    try {
      validateStateConfig(c);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  StateConfig c;
  c.min_inlier_ratio = 0.0;
  EXPECT_NE(message(c).find("state.min_inlier_ratio"), std::string::npos);
  c = StateConfig{};
  c.min_inliers_floor = 20;
  EXPECT_NE(message(c).find("state.min_inliers_floor"), std::string::npos);
  c = StateConfig{};
  c.lost_after_frames = c.degrade_after_frames;
  EXPECT_NE(message(c).find("state.lost_after_frames"), std::string::npos);
  c = StateConfig{};
  c.init_fallback_frames = 1;
  EXPECT_NE(message(c).find("state.init_fallback_frames"), std::string::npos);
  EXPECT_EQ(message(StateConfig{}), "");
}

}  // namespace
}  // namespace lanegeo::core
