#include "lanegeo/service/localization_service.hpp"

#include "lanegeo/service/service_node.hpp"
#include "lanegeo/service/status_report.hpp"

namespace lanegeo::service {

namespace {

using Clock = std::chrono::steady_clock;
constexpr std::chrono::milliseconds kPollPeriod{100};  // stop-flag check of idle threads

}  // namespace

LocalizationService::LocalizationService(ServiceConfig config, const EdgeFactory& make_edge)
    : config_(std::move(config)), frames_(config_.detections.queue_size) {
  maps_.set(loadStartupMap(config_));
  session_ = std::make_unique<VehicleSession>(config_, static_cast<SessionOutput&>(*this));
  EdgeCallbacks cb;
  cb.on_odometry = [this](const core::StampedPose& p) { session_->onOdometry(p); };
  cb.on_detections = [this](core::DetectionFrame&& f) { onDetections(std::move(f)); };
  cb.on_map_request = [this](const MapRequest& r, const RequestId& id) { requests_.push(r, id); };
  cb.on_initial_pose = [this](const InitialPoseRequest& r) { session_->onInitialPose(r); };
  cb.on_odometry_lost = [this](std::uint64_t n) { session_->stats().odometry_lost_in_transit += n; };
  cb.on_detections_lost = [this](std::uint64_t n) { session_->stats().frames_lost_in_transit += n; };
  edge_ = make_edge ? make_edge(config_, std::move(cb)) : makeDdsEdge(config_, std::move(cb));
}

LocalizationService::~LocalizationService() {
  stop();
  edge_.reset();  // listeners stop before the buffers they write to go away
}

void LocalizationService::start() {
  running_ = true;
  worker_ = std::thread([this] { workerLoop(); });
  map_thread_ = std::thread([this] {
    mapLoop(requests_, running_, config_, maps_, session_->stats(),
            [this](const RequestId& id, const MapReply& r, std::chrono::milliseconds wait) {
              edge_->sendReply(id, r, wait);
            });
  });
  diagnostics_thread_ = std::thread([this] { diagnosticsLoop(); });
}

void LocalizationService::stop() {
  if (!running_.exchange(false)) return;
  frames_.close();
  requests_.wake();
  if (worker_.joinable()) worker_.join();
  if (map_thread_.joinable()) map_thread_.join();
  if (diagnostics_thread_.joinable()) diagnostics_thread_.join();
}

void LocalizationService::onDetections(core::DetectionFrame&& frame) {
  if (frames_.push(session_->receive(std::move(frame)))) {
    session_->stats().drop(DropReason::QueueOverflow);
  }
}

void LocalizationService::workerLoop() {
  // Runs until stop(); then drains what was queued before (pop returns nullopt when empty).
  while (true) {
    auto queued = frames_.pop(kPollPeriod);
    if (!queued) {
      if (!running_) return;
      continue;
    }
    session_->process(std::move(*queued), maps_.current(), running_);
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
    const VehicleSession& s = *session_;
    DiagnosticsInput in;
    in.stamp = systemSeconds();
    in.hardware_id = config_.ns.empty() ? "lanegeo" : "lanegeo" + config_.ns;
    in.map = maps_.current();
    in.health = serviceHealth(in.map != nullptr, now - s.lastOdometryWall(), config_.odometry.timeout_s,
                              now - s.lastDetectionWall(), config_.detections.timeout_s, s.lastState(),
                              s.lastReason());
    in.stats = &s.stats();
    in.queue_depth = frames_.size();
    in.odometry_buffered = s.odometryBuffered();
    edge_->publishDiagnostics(diagnosticsReport(in));
    // Idle (no frame status lately): a status anyway, so health checks see the state.
    if (now - s.lastStatusWall() > config_.diagnostics_period_s) {
      edge_->publishStatus(statusOnly(in.stamp, in.health.state, in.health.reason, s.stats().droppedTotal()));
    }
  }
}

}  // namespace lanegeo::service
