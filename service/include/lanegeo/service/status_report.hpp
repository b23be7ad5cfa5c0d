// The status and diagnostics reports built from the Localizer's estimates and the
// service's counters. Pure functions on service types: no DDS, no threads (the edge turns
// them into LocalizationStatus and DiagnosticArray samples).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "lanegeo/core/estimate.hpp"
#include "lanegeo/service/map_store.hpp"
#include "lanegeo/service/service_stats.hpp"

namespace lanegeo::service {

/// One lanegeo_msgs/msg/LocalizationStatus. The figures of the method are 0 for a status
/// without an estimate.
struct StatusReport {
  double stamp = 0.0;  // s (detection stamp; the system clock when idle)
  core::TrackingState state = core::TrackingState::Initializing;
  std::string reason;
  std::uint64_t frames_dropped = 0;
  double pseudo_entropy_per_m = 0.0;
  core::SearchArea search_area;
  std::uint32_t detection_points = 0;
  std::uint32_t map_points = 0;
  std::uint32_t inliers = 0;
  core::Pose2 correction;
  double processing_time_ms = 0.0;
};

/// The per-frame status of a processed frame.
StatusReport statusFromEstimate(const core::Estimate& e, std::uint64_t frames_dropped);

/// A status without an estimate (a dropped frame, or the periodic one when idle).
StatusReport statusOnly(double stamp, core::TrackingState state, const std::string& reason,
                        std::uint64_t frames_dropped);

struct ServiceHealth {
  core::TrackingState state = core::TrackingState::Initializing;
  std::string reason;
};

/// The service-level state: no map -> INITIALIZING ("no map loaded"); no odometry or no
/// detections for longer than their timeouts -> DEGRADED naming which and for how long;
/// otherwise the Localizer's last state and reason.
ServiceHealth serviceHealth(bool has_map, double since_odometry_s, double odometry_timeout_s,
                            double since_detections_s, double detections_timeout_s,
                            core::TrackingState localizer_state, const std::string& localizer_reason);

struct DiagnosticsInput {
  double stamp = 0.0;  // s
  std::string hardware_id;
  ServiceHealth health;
  const ServiceStats* stats = nullptr;
  std::shared_ptr<const LoadedMap> map;
  std::size_t queue_depth = 0;
  std::size_t odometry_buffered = 0;
};

/// One diagnostic_msgs/msg/DiagnosticArray holding one DiagnosticStatus.
struct DiagnosticsReport {
  double stamp = 0.0;  // s
  std::string name;
  std::string hardware_id;
  std::uint8_t level = 0;  // 0 OK, 1 WARN, 2 ERROR
  std::string message;
  std::vector<std::pair<std::string, std::string>> values;  // key, value
};

/// "lanegeo: localization" with level OK (TRACKING), WARN (INITIALIZING, DEGRADED) or
/// ERROR (LOST), and the counters as key-values: state, reason, frames_received,
/// frames_processed, frames_dropped, dropped_<reason> for every reason,
/// frames_lost_in_transit, odometry_received, odometry_lost_in_transit,
/// odometry_rejected_nonfinite, odometry_rejected_out_of_order, odometry_clock_jumps, initial_poses_received,
/// initial_poses_applied, initial_poses_rejected, latency_p50_ms,
/// latency_p99_ms, latency_max_ms (last 60 s), queue_depth, odometry_buffered, map_path,
/// map_markings, map_length_m, map_requests, map_requests_failed.
DiagnosticsReport diagnosticsReport(const DiagnosticsInput& in);

}  // namespace lanegeo::service
