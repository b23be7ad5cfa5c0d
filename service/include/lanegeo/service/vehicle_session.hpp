// One vehicle's localisation: its odometry buffer, Localizer, counters and last state,
// and the per-frame step (prior at the detection stamp, map swap between frames, the
// method, pose and status out). The single-vehicle service runs one; the fleet service
// one per vehicle. process() is called by one thread at a time (the caller orders frames).
#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "lanegeo/core/detection_frame.hpp"
#include "lanegeo/core/localizer.hpp"
#include "lanegeo/service/frame_queue.hpp"
#include "lanegeo/service/map_store.hpp"
#include "lanegeo/service/odometry_buffer.hpp"
#include "lanegeo/service/service_config.hpp"
#include "lanegeo/service/service_edge.hpp"
#include "lanegeo/service/service_stats.hpp"

namespace lanegeo::service {

class VehicleSession {
 public:
  /// `output` must outlive the session.
  VehicleSession(const ServiceConfig& config, SessionOutput& output);

  /// Listener side: copies the pose into the odometry buffer (counted).
  void onOdometry(const core::StampedPose& pose);
  /// Listener side: counts a received frame and stamps its receipt.
  QueuedFrame receive(core::DetectionFrame&& frame);
  /// Listener side: keeps the pose (the newest one wins) for the next frame, which
  /// re-initialises the Localizer around it before it is processed (counted).
  void onInitialPose(const InitialPoseRequest& request);

  /// One frame on `map` (nullptr = none loaded). Waits for odometry up to
  /// odometry.wait_ms while `running` holds.
  void process(QueuedFrame&& queued, const std::shared_ptr<const LoadedMap>& map,
               const std::atomic<bool>& running);
  /// Counts a frame dropped before process() and publishes its status.
  void drop(double stamp, DropReason reason);
  /// Before the first frame, on the thread that runs process(): continues the track of
  /// `snapshot` (another shard's) when it is usable and at most `max_age_s` older than
  /// `first_stamp`, the first frame's stamp. Returns whether it did (else a cold start).
  bool warmStart(const core::TrackSnapshot& snapshot, double first_stamp, double max_age_s);
  /// The track after the last frame used (any thread; invalid before the first).
  core::TrackSnapshot lastSnapshot() const;

  ServiceStats& stats() { return stats_; }
  const ServiceStats& stats() const { return stats_; }
  std::size_t odometryBuffered() const { return odometry_.size(); }
  core::TrackingState lastState() const { return static_cast<core::TrackingState>(last_state_.load()); }
  std::string lastReason() const;
  double lastDetectionWall() const { return last_detection_wall_s_; }
  double lastOdometryWall() const { return last_odometry_wall_s_; }
  double lastStatusWall() const { return last_status_wall_s_; }

 private:
  Prior waitForPrior(double stamp, const std::atomic<bool>& running);
  /// The pending initial pose, if any, applied to the Localizer; "" or the status note.
  std::string applyInitialPose(const Prior& frame_prior);
  void publishTransform(const core::Estimate& e, const core::Pose2& prior);
  /// markers.enabled: whether this frame's markers are due (then the Localizer records the
  /// frame's detail); after it, publishes them.
  bool markersDue(double stamp);
  void publishMarkers(const core::Estimate& e, const core::Frame& frame, const LoadedMap* map);
  /// After the odometry's clock jumped back: the Localizer restarts around the last pose
  /// (its covariance the search area), or from scratch without one; the status note.
  std::string restartAfterClockJump();

  const ServiceConfig& config_;
  SessionOutput& output_;
  ServiceStats stats_;
  OdometryBuffer odometry_;
  core::Localizer localizer_;                        // process() only
  core::Estimate estimate_;                          // process() only: the last frame's
  MarkerThrottle markers_;                           // process() only
  std::shared_ptr<const LoadedMap> localizer_map_;   // process() only
  std::optional<core::InitialPose> last_track_;      // process() only: last pose, its prior
  std::atomic<bool> clock_jump_pending_{false};
  std::atomic<double> last_detection_wall_s_{0.0};
  std::atomic<double> last_odometry_wall_s_{0.0};
  std::atomic<double> last_status_wall_s_{0.0};
  std::atomic<std::uint8_t> last_state_{0};
  mutable std::mutex reason_mutex_;
  std::string last_reason_;
  core::TrackSnapshot last_snapshot_;  // under reason_mutex_
  std::mutex initial_mutex_;
  std::optional<InitialPoseRequest> initial_pose_;  // under initial_mutex_
};

/// Wall-clock seconds of the steady clock (idle and timeout checks).
double wallSeconds();
/// The system clock in seconds: the stamp of messages not tied to a frame.
double systemSeconds();

}  // namespace lanegeo::service
