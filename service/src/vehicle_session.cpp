#include "lanegeo/service/vehicle_session.hpp"

#include <thread>

namespace lanegeo::service {

namespace {

using Clock = std::chrono::steady_clock;

/// The drop reason of a frame the Localizer skipped (frame_used == false).
DropReason dropReasonOf(core::FrameStatus status) {
  switch (status) {
    case core::FrameStatus::InvalidStamp: return DropReason::InvalidStamp;
    case core::FrameStatus::OutOfOrder: return DropReason::OutOfOrder;
    case core::FrameStatus::InvalidPrior: return DropReason::InvalidPrior;
    default: return DropReason::InternalError;
  }
}

DropReason dropReasonOf(PriorStatus status) {
  switch (status) {
    case PriorStatus::Empty: return DropReason::NoOdometry;
    case PriorStatus::TooOld: return DropReason::OdometryTooOld;
    case PriorStatus::Gap: return DropReason::OdometryGap;
    default: return DropReason::OdometryNotCovered;
  }
}

}  // namespace

double wallSeconds() {
  return std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
}

double systemSeconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

VehicleSession::VehicleSession(const ServiceConfig& config, SessionOutput& output)
    : config_(config),
      output_(output),
      odometry_(config.odometry),
      localizer_(config.localizer, config.seed),
      markers_(config.markers.max_rate_hz) {
  const double now = wallSeconds();
  last_detection_wall_s_ = now;
  last_odometry_wall_s_ = now;
}

void VehicleSession::onOdometry(const core::StampedPose& pose) {
  stats_.odometry_received++;
  switch (odometry_.push(pose)) {
    case OdometryPush::Accepted: last_odometry_wall_s_ = wallSeconds(); break;
    case OdometryPush::NonFinite: stats_.odometry_rejected_nonfinite++; break;
    case OdometryPush::OutOfOrder: stats_.odometry_rejected_out_of_order++; break;
    case OdometryPush::ClockJumpBack:
      stats_.odometry_clock_jumps++;
      last_odometry_wall_s_ = wallSeconds();
      clock_jump_pending_ = true;
      break;
  }
}

QueuedFrame VehicleSession::receive(core::DetectionFrame&& frame) {
  stats_.frames_received++;
  std::uint64_t nonfinite = 0;
  for (const auto& marking : frame.markings) {
    for (const auto& p : marking.points) nonfinite += p.allFinite() ? 0 : 1;
  }
  if (nonfinite > 0) stats_.detection_points_rejected_nonfinite += nonfinite;
  last_detection_wall_s_ = wallSeconds();
  return {std::move(frame), Clock::now()};
}

void VehicleSession::onInitialPose(const InitialPoseRequest& request) {
  stats_.initial_poses_received++;
  std::lock_guard<std::mutex> lock(initial_mutex_);
  initial_pose_ = request;
}

std::string VehicleSession::applyInitialPose(const Prior& frame_prior) {
  std::optional<InitialPoseRequest> r;
  {
    std::lock_guard<std::mutex> lock(initial_mutex_);
    r.swap(initial_pose_);
  }
  if (!r) return "";
  const std::string where = "initialpose (" + std::to_string(r->pose.x) + ", " + std::to_string(r->pose.y) +
                            ", " + std::to_string(r->pose.yaw) + ")";
  if (!r->frame_id.empty() && r->frame_id != config_.frames.map) {
    stats_.initial_poses_rejected++;
    return where + " ignored: frame_id '" + r->frame_id + "' is not the map frame '" + config_.frames.map + "'";
  }
  // The odometry at the pose's stamp; a stamp it does not cover (0 = now) is this frame's.
  const Prior at = r->stamp > 0.0 ? odometry_.priorAt(r->stamp) : Prior{};
  core::InitialPose initial;
  initial.pose = r->pose;
  initial.covariance = r->covariance;
  initial.odometry = at.status == PriorStatus::Ok ? at.pose : frame_prior.pose;
  if (!localizer_.reinitialise(initial, config_.initial_pose)) {
    stats_.initial_poses_rejected++;
    return where + " ignored: " + core::initialPoseProblem(initial);
  }
  stats_.initial_poses_applied++;
  return where + " received, Localizer re-initialised" +
         (at.status == PriorStatus::Ok ? "" : " (its stamp taken as this frame's)");
}

void VehicleSession::publishTransform(const core::Estimate& e, const core::Pose2& prior) {
  const FramesConfig& f = config_.frames;
  if (f.publish == TfPublish::Off) return;
  TransformReport t;
  t.stamp = e.stamp;
  t.parent = f.map;
  if (f.publish == TfPublish::MapToBaseLink) {
    t.child = f.base_link;
    t.transform = e.pose;
  } else {  // map -> odom such that map -> odom -> base_link (the prior) is the pose
    t.child = f.odom;
    t.transform = e.pose.compose(prior.inverse());
  }
  output_.publishTransform(t);
}

bool VehicleSession::markersDue(double stamp) {
  if (!config_.markers.enabled) return false;
  const bool due = markers_.due(stamp, wallSeconds());
  localizer_.recordFrameDetail(due);  // the detail only of frames that are drawn
  return due;
}

void VehicleSession::publishMarkers(const core::Estimate& e, const core::Frame& frame, const LoadedMap* map) {
  output_.publishMarkers(buildMarkers(e, localizer_.frameDetail(), frame.markings, map ? map->map.get() : nullptr,
                                      config_.markers, config_.frames.map));
  markers_.published(e.stamp, wallSeconds());
}

std::string VehicleSession::restartAfterClockJump() {
  // The odometry's poses go on where they were (only its stamps jumped), so the last pose
  // and the prior it was estimated with place the next frame as any odometry step would.
  if (last_track_ && localizer_.reinitialise(*last_track_, config_.initial_pose)) {
    return "odometry clock jumped back: track restarted around its last pose";
  }
  localizer_.reset();
  return "odometry clock jumped back: track restarted";
}

bool VehicleSession::warmStart(const core::TrackSnapshot& snapshot, double first_stamp, double max_age_s) {
  const double age = first_stamp - snapshot.stamp;
  if (!(age > 0.0 && age <= max_age_s)) return false;  // also: a NaN stamp
  return localizer_.warmStart(snapshot);
}

core::TrackSnapshot VehicleSession::lastSnapshot() const {
  std::lock_guard<std::mutex> lock(reason_mutex_);
  return last_snapshot_;
}

std::string VehicleSession::lastReason() const {
  std::lock_guard<std::mutex> lock(reason_mutex_);
  return last_reason_;
}

Prior VehicleSession::waitForPrior(double stamp, const std::atomic<bool>& running) {
  const auto deadline = Clock::now() + std::chrono::duration<double, std::milli>(config_.odometry.wait_ms);
  Prior prior = odometry_.priorAt(stamp);
  while (prior.status == PriorStatus::NotCovered && Clock::now() < deadline && running &&
         odometry_.worthWaiting(stamp)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    prior = odometry_.priorAt(stamp);
  }
  return prior;
}

void VehicleSession::drop(double stamp, DropReason reason) {
  stats_.drop(reason);
  output_.publishStatus(statusOnly(stamp, lastState(), std::string("frame dropped: ") + toString(reason),
                                   stats_.droppedTotal()));
  last_status_wall_s_ = wallSeconds();
}

void VehicleSession::process(QueuedFrame&& queued, const std::shared_ptr<const LoadedMap>& map,
                             const std::atomic<bool>& running) {
  // 1 prior at the detection stamp from the odometry buffer (waits, bounded, if needed)
  const Prior prior = waitForPrior(queued.frame.stamp, running);
  if (prior.status != PriorStatus::Ok) return drop(queued.frame.stamp, dropReasonOf(prior.status));
  const std::string jump_note = clock_jump_pending_.exchange(false) ? restartAfterClockJump() : "";
  // 2 the map of this frame: a load_map swap takes effect here, between frames
  if (map != localizer_map_) {
    localizer_map_ = map;
    localizer_.setMap(map ? map->map : nullptr);
  }
  // 3 the method
  core::Frame frame;
  frame.stamp = queued.frame.stamp;
  frame.prior = prior.pose;
  frame.markings = std::move(queued.frame.markings);
  std::string initial_note = applyInitialPose(prior);  // initialpose: between frames
  if (!jump_note.empty()) initial_note = initial_note.empty() ? jump_note : jump_note + "; " + initial_note;
  const bool markers_due = markersDue(frame.stamp);
  localizer_.process(frame, estimate_);  // the estimate's buffers are kept between frames
  const core::Estimate& e = estimate_;
  if (!e.frame_used) return drop(queued.frame.stamp, dropReasonOf(e.status));
  // 4 outputs, stamped with the detection stamp
  stats_.frames_processed++;
  if (e.pose_valid) {
    last_track_ = core::InitialPose{e.pose, e.covariance, frame.prior};
    output_.publishPose(e);
    publishTransform(e, frame.prior);
    if (markers_due) publishMarkers(e, frame, map.get());
  }
  StatusReport status = statusFromEstimate(e, stats_.droppedTotal());
  if (!initial_note.empty()) status.reason = initial_note + "; " + status.reason;
  output_.publishStatus(status);
  last_state_ = static_cast<std::uint8_t>(e.state);
  core::TrackSnapshot snapshot = localizer_.snapshot();
  {
    std::lock_guard<std::mutex> lock(reason_mutex_);
    last_reason_ = e.reason;
    last_snapshot_ = std::move(snapshot);
  }
  last_status_wall_s_ = wallSeconds();
  stats_.recordLatency(std::chrono::duration<double, std::milli>(Clock::now() - queued.received).count());
  stats_.recordProcessing(e.timings.total_ms);
}

}  // namespace lanegeo::service
