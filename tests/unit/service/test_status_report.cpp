// Service health rule, latency percentiles and the diagnostics key-values.
#include <gtest/gtest.h>

#include <map>

#include "lanegeo/service/status_report.hpp"

namespace {

using namespace lanegeo;
using core::TrackingState;

TEST(ServiceHealth, FollowsTheDocumentedRule) {
  EXPECT_EQ(service::serviceHealth(false, 0, 1, 0, 2, TrackingState::Tracking, "").reason, "no map loaded");
  const auto odo = service::serviceHealth(true, 1.5, 1.0, 0.1, 2.0, TrackingState::Tracking, "");
  EXPECT_EQ(odo.state, TrackingState::Degraded);
  EXPECT_EQ(odo.reason, "no odometry for 1.5 s");
  const auto det = service::serviceHealth(true, 0.1, 1.0, 2.5, 2.0, TrackingState::Tracking, "");
  EXPECT_EQ(det.reason, "no detections for 2.5 s");
  EXPECT_EQ(service::serviceHealth(true, 0.1, 1.0, 0.1, 2.0, TrackingState::Lost, "x").state,
            TrackingState::Lost);
}

TEST(ServiceStats, NearestRankPercentiles) {
  service::ServiceStats s;
  for (int i = 1; i <= 100; ++i) s.recordLatency(i);  // 1..100 ms
  const auto l = s.latency();
  EXPECT_EQ(l.samples, 100U);
  EXPECT_EQ(l.p50_ms, 50.0);
  EXPECT_EQ(l.p99_ms, 99.0);
  EXPECT_EQ(l.max_ms, 100.0);
}

TEST(Diagnostics, CarryTheCountersAsKeyValues) {
  service::ServiceStats s;
  s.frames_received = 12;
  s.frames_processed = 9;
  s.drop(service::DropReason::OdometryGap);
  s.drop(service::DropReason::QueueOverflow);
  s.drop(service::DropReason::QueueOverflow);
  service::DiagnosticsInput in;
  in.hardware_id = "lanegeo/car7";
  in.health = {TrackingState::Lost, "too few associations"};
  in.stats = &s;
  const auto st = service::diagnosticsReport(in);
  EXPECT_EQ(st.level, 2);  // ERROR for LOST
  EXPECT_EQ(st.hardware_id, "lanegeo/car7");
  std::map<std::string, std::string> kv(st.values.begin(), st.values.end());
  EXPECT_EQ(kv["frames_received"], "12");
  EXPECT_EQ(kv["frames_processed"], "9");
  EXPECT_EQ(kv["frames_dropped"], "3");
  EXPECT_EQ(kv["dropped_queue_overflow"], "2");
  EXPECT_EQ(kv["dropped_odometry_gap"], "1");
  EXPECT_EQ(kv["state"], "LOST");
}

}  // namespace
