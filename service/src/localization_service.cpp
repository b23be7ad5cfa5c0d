#include "lanegeo/service/localization_service.hpp"

#include <cmath>

#include "lanegeo/service/status_report.hpp"

namespace lanegeo::service {

namespace {

using Clock = std::chrono::steady_clock;
constexpr std::chrono::milliseconds kPollPeriod{100};  // stop-flag check of idle threads

double wallSeconds() {
  return std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
}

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

/// Stamp of messages not tied to a frame (diagnostics, idle status): the system clock.
double systemSeconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace

LocalizationService::LocalizationService(ServiceConfig config)
    : config_(std::move(config)),
      odometry_(config_.odometry),
      frames_(config_.detections.queue_size),
      localizer_(config_.localizer, config_.seed) {
  if (!config_.maps.startup.empty()) {
    MapRequest startup;
    startup.url = config_.maps.startup;
    const MapLoadOutcome out = loadMap(startup, config_.maps, config_.localizer.map);
    if (out.result != MapLoadResult::Success) {
      throw std::runtime_error("maps.startup: " + std::string(toString(out.result)) + ": " + out.message);
    }
    maps_.set(out.map);
  }
  NodeCallbacks cb;
  cb.on_odometry = [this](const core::StampedPose& p) { onOdometry(p); };
  cb.on_detections = [this](io::DetectionFrame&& f) { onDetections(std::move(f)); };
  cb.on_map_request = [this](const MapRequest& r, const RequestId& id) { onMapRequest(r, id); };
  const double now = wallSeconds();
  last_detection_wall_s_ = now;
  last_odometry_wall_s_ = now;
  node_ = std::make_unique<ServiceNode>(config_, std::move(cb));
}

LocalizationService::~LocalizationService() {
  stop();
  node_.reset();  // listeners stop before the buffers they write to go away
}

std::string LocalizationService::mapSummary() const {
  const auto m = maps_.current();
  if (!m) return "no map loaded (load one with the load_map service)";
  return m->path + ": " + std::to_string(m->markings) + " markings, " +
         std::to_string(static_cast<long>(std::lround(m->length_m))) + " m";
}

void LocalizationService::start() {
  running_ = true;
  worker_ = std::thread([this] { workerLoop(); });
  map_thread_ = std::thread([this] { mapLoop(); });
  diagnostics_thread_ = std::thread([this] { diagnosticsLoop(); });
}

void LocalizationService::stop() {
  if (!running_.exchange(false)) return;
  frames_.close();
  requests_cv_.notify_all();
  if (worker_.joinable()) worker_.join();
  if (map_thread_.joinable()) map_thread_.join();
  if (diagnostics_thread_.joinable()) diagnostics_thread_.join();
}

void LocalizationService::onOdometry(const core::StampedPose& pose) {
  stats_.odometry_received++;
  switch (odometry_.push(pose)) {
    case OdometryPush::Accepted: last_odometry_wall_s_ = wallSeconds(); break;
    case OdometryPush::NonFinite: stats_.odometry_rejected_nonfinite++; break;
    case OdometryPush::OutOfOrder: stats_.odometry_rejected_out_of_order++; break;
  }
}

void LocalizationService::onDetections(io::DetectionFrame&& frame) {
  stats_.frames_received++;
  last_detection_wall_s_ = wallSeconds();
  if (frames_.push({std::move(frame), Clock::now()})) stats_.drop(DropReason::QueueOverflow);
}

void LocalizationService::onMapRequest(const MapRequest& request, const RequestId& id) {
  {
    std::lock_guard<std::mutex> lock(requests_mutex_);
    requests_.push_back({request, id});
  }
  requests_cv_.notify_one();
}

void LocalizationService::workerLoop() {
  // Runs until stop(); then drains what was queued before (pop returns nullopt when empty).
  while (true) {
    auto queued = frames_.pop(kPollPeriod);
    if (!queued) {
      if (!running_) return;
      continue;
    }
    processFrame(std::move(*queued));
  }
}

Prior LocalizationService::waitForPrior(double stamp) {
  const auto deadline = Clock::now() + std::chrono::duration<double, std::milli>(config_.odometry.wait_ms);
  Prior prior = odometry_.priorAt(stamp);
  while (prior.status == PriorStatus::NotCovered && Clock::now() < deadline && running_) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    prior = odometry_.priorAt(stamp);
  }
  return prior;
}

void LocalizationService::publishDropped(const io::DetectionFrame& frame, DropReason reason) {
  stats_.drop(reason);
  auto status = statusOnly(frame.stamp, static_cast<core::TrackingState>(last_state_.load()),
                           std::string("frame dropped: ") + toString(reason), stats_.droppedTotal());
  node_->publishStatus(status);
  last_status_wall_s_ = wallSeconds();
}

void LocalizationService::processFrame(QueuedFrame&& queued) {
  // 1 prior at the detection stamp from the odometry buffer (waits, bounded, if needed)
  const Prior prior = waitForPrior(queued.frame.stamp);
  if (prior.status != PriorStatus::Ok) return publishDropped(queued.frame, dropReasonOf(prior.status));
  // 2 the map of this frame: a load_map swap takes effect here, between frames
  if (auto current = maps_.current(); current != localizer_map_) {
    localizer_map_ = current;
    localizer_.setMap(current ? current->map : nullptr);
  }
  // 3 the method
  core::Frame frame;
  frame.stamp = queued.frame.stamp;
  frame.prior = prior.pose;
  frame.markings = std::move(queued.frame.markings);
  const core::Estimate e = localizer_.process(frame);
  if (!e.frame_used) return publishDropped(queued.frame, dropReasonOf(e.status));
  // 4 outputs, stamped with the detection stamp
  stats_.frames_processed++;
  if (e.pose_valid) node_->publishPose(e);
  auto status = statusFromEstimate(e, stats_.droppedTotal());
  node_->publishStatus(status);
  last_state_ = static_cast<std::uint8_t>(e.state);
  {
    std::lock_guard<std::mutex> lock(reason_mutex_);
    last_reason_ = e.reason;
  }
  last_status_wall_s_ = wallSeconds();
  stats_.recordLatency(std::chrono::duration<double, std::milli>(Clock::now() - queued.received).count());
}

void LocalizationService::mapLoop() {
  while (running_) {
    PendingRequest pending;
    {
      std::unique_lock<std::mutex> lock(requests_mutex_);
      requests_cv_.wait_for(lock, kPollPeriod, [this] { return !requests_.empty() || !running_; });
      if (requests_.empty()) continue;
      pending = std::move(requests_.front());
      requests_.pop_front();
    }
    stats_.map_requests++;
    const MapLoadOutcome out = loadMap(pending.request, config_.maps, config_.localizer.map);
    lanegeo_msgs::srv::LoadMap_Response response;
    response.result(static_cast<std::uint8_t>(out.result));
    response.message(out.message);
    if (out.result == MapLoadResult::Success) {
      maps_.set(out.map);  // a failed load keeps the previous map serving
      response.markings(static_cast<std::uint32_t>(out.map->markings));
      response.length_m(out.map->length_m);
    } else {
      stats_.map_requests_failed++;
    }
    node_->sendReply(pending.id, response,
                     std::chrono::milliseconds(static_cast<long>(config_.reply_wait_ms)));
  }
}

void LocalizationService::diagnosticsLoop() {
  const auto period = std::chrono::duration<double>(config_.diagnostics_period_s);
  auto next = Clock::now();
  while (running_) {
    next += std::chrono::duration_cast<Clock::duration>(period);
    while (running_ && Clock::now() < next) {
      std::this_thread::sleep_for(std::min<Clock::duration>(kPollPeriod, next - Clock::now()));
    }
    if (!running_) return;
    const double now = wallSeconds();
    std::string reason;
    {
      std::lock_guard<std::mutex> lock(reason_mutex_);
      reason = last_reason_;
    }
    DiagnosticsInput in;
    in.stamp = systemSeconds();
    in.hardware_id = config_.ns.empty() ? "lanegeo" : "lanegeo" + config_.ns;
    in.map = maps_.current();
    in.health = serviceHealth(in.map != nullptr, now - last_odometry_wall_s_, config_.odometry.timeout_s,
                              now - last_detection_wall_s_, config_.detections.timeout_s,
                              static_cast<core::TrackingState>(last_state_.load()), reason);
    in.stats = &stats_;
    in.queue_depth = frames_.size();
    in.odometry_buffered = odometry_.size();
    auto diagnostics = diagnosticsMessage(in);
    node_->publishDiagnostics(diagnostics);
    // Idle (no frame status lately): a status anyway, so health checks see the state.
    if (now - last_status_wall_s_ > config_.diagnostics_period_s) {
      auto status = statusOnly(in.stamp, in.health.state, in.health.reason, stats_.droppedTotal());
      node_->publishStatus(status);
    }
  }
}

}  // namespace lanegeo::service
