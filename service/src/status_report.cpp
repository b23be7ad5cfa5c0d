#include "lanegeo/service/status_report.hpp"

#include <cstdio>

namespace lanegeo::service {

namespace {

std::string number(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

StatusReport statusFromEstimate(const core::Estimate& e, std::uint64_t frames_dropped) {
  StatusReport s = statusOnly(e.stamp, e.state, e.reason, frames_dropped);
  s.pseudo_entropy_per_m = e.pseudo_entropy_per_m;
  s.search_area = e.search_area;
  s.detection_points = static_cast<std::uint32_t>(e.counts.detection_points);
  s.map_points = static_cast<std::uint32_t>(e.counts.local_map_points);
  s.inliers = static_cast<std::uint32_t>(e.counts.inliers);
  s.correction = e.correction;
  s.processing_time_ms = e.timings.total_ms;
  return s;
}

StatusReport statusOnly(double stamp, core::TrackingState state, const std::string& reason,
                        std::uint64_t frames_dropped) {
  StatusReport s;
  s.stamp = stamp;
  s.state = state;
  s.reason = reason;
  s.frames_dropped = frames_dropped;
  return s;
}

ServiceHealth serviceHealth(bool has_map, double since_odometry_s, double odometry_timeout_s,
                            double since_detections_s, double detections_timeout_s,
                            core::TrackingState localizer_state, const std::string& localizer_reason) {
  if (!has_map) return {core::TrackingState::Initializing, "no map loaded"};
  if (since_odometry_s > odometry_timeout_s) {
    return {core::TrackingState::Degraded, "no odometry for " + number(since_odometry_s, 1) + " s"};
  }
  if (since_detections_s > detections_timeout_s) {
    return {core::TrackingState::Degraded,
            "no detections for " + number(since_detections_s, 1) + " s"};
  }
  return {localizer_state, localizer_reason};
}

DiagnosticsReport diagnosticsReport(const DiagnosticsInput& in) {
  DiagnosticsReport st;
  st.stamp = in.stamp;
  st.name = "lanegeo: localization";
  st.hardware_id = in.hardware_id;
  switch (in.health.state) {
    case core::TrackingState::Tracking: st.level = 0; break;
    case core::TrackingState::Lost: st.level = 2; break;
    default: st.level = 1; break;
  }
  st.message = std::string(core::toString(in.health.state)) +
               (in.health.reason.empty() ? "" : ": " + in.health.reason);
  auto add = [&st](const std::string& key, const std::string& value) { st.values.emplace_back(key, value); };
  add("state", core::toString(in.health.state));
  add("reason", in.health.reason);
  const ServiceStats& s = *in.stats;
  add("frames_received", std::to_string(s.frames_received.load()));
  add("frames_processed", std::to_string(s.frames_processed.load()));
  add("frames_dropped", std::to_string(s.droppedTotal()));
  for (std::size_t r = 0; r < static_cast<std::size_t>(DropReason::kCount); ++r) {
    const auto reason = static_cast<DropReason>(r);
    add(std::string("dropped_") + toString(reason), std::to_string(s.dropped(reason)));
  }
  add("frames_lost_in_transit", std::to_string(s.frames_lost_in_transit.load()));
  add("odometry_received", std::to_string(s.odometry_received.load()));
  add("odometry_lost_in_transit", std::to_string(s.odometry_lost_in_transit.load()));
  add("odometry_rejected_nonfinite", std::to_string(s.odometry_rejected_nonfinite.load()));
  add("odometry_rejected_out_of_order", std::to_string(s.odometry_rejected_out_of_order.load()));
  add("odometry_clock_jumps", std::to_string(s.odometry_clock_jumps.load()));
  add("detection_points_rejected_nonfinite", std::to_string(s.detection_points_rejected_nonfinite.load()));
  add("initial_poses_received", std::to_string(s.initial_poses_received.load()));
  add("initial_poses_applied", std::to_string(s.initial_poses_applied.load()));
  add("initial_poses_rejected", std::to_string(s.initial_poses_rejected.load()));
  const LatencySummary lat = s.latency();
  add("latency_p50_ms", number(lat.p50_ms, 3));
  add("latency_p99_ms", number(lat.p99_ms, 3));
  add("latency_max_ms", number(lat.max_ms, 3));
  add("latency_samples", std::to_string(lat.samples));
  add("queue_depth", std::to_string(in.queue_depth));
  add("odometry_buffered", std::to_string(in.odometry_buffered));
  add("map_path", in.map ? in.map->path : "");
  add("map_markings", std::to_string(in.map ? in.map->markings : 0));
  add("map_length_m", number(in.map ? in.map->length_m : 0.0, 1));
  add("map_requests", std::to_string(s.map_requests.load()));
  add("map_requests_failed", std::to_string(s.map_requests_failed.load()));
  return st;
}

}  // namespace lanegeo::service
