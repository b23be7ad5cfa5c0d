#include "lanegeo/service/fleet_service.hpp"

#include <algorithm>

#include "lanegeo/service/fleet_node.hpp"
#include "lanegeo/service/status_report.hpp"

namespace lanegeo::service {

namespace {

using Clock = std::chrono::steady_clock;
constexpr std::chrono::milliseconds kPollPeriod{100};  // housekeeping and stop-flag checks

std::string withoutSlash(const std::string& ns) { return ns.empty() || ns[0] != '/' ? ns : ns.substr(1); }

// Vehicles known (served here or by another shard) per vehicle this shard may serve: a
// fleet of up to 8 shards at max_vehicles each.
constexpr std::size_t kKnownPerServed = 8;

ServiceConfig withShardId(ServiceConfig c) {
  if (c.fleet.shard_id.empty()) c.fleet.shard_id = defaultShardId();
  return c;
}

}  // namespace

bool admitsVehicle(const FleetConfig& fleet, const std::string& ns) {
  if (fleet.vehicles.empty() && fleet.pattern.empty()) return true;
  const std::string name = withoutSlash(ns);
  for (const auto& v : fleet.vehicles) {
    if (withoutSlash(v) == name) return true;
  }
  return !fleet.pattern.empty() && std::regex_match(name, std::regex(fleet.pattern, std::regex::ECMAScript));
}

FleetService::FleetService(ServiceConfig config, const FleetEdgeFactory& make_edge)
    : config_(withShardId(std::move(config))),
      scheduler_(config_.workers, config_.detections.queue_size,
                 [this](const std::string& ns, QueuedFrame&& f) { process(ns, std::move(f)); },
                 config_.fleet.max_frame_rate_hz),
      shards_(config_.fleet.shard_id) {
  maps_.set(loadStartupMap(config_));
  FleetCallbacks cb;
  cb.on_vehicle_seen = [this](const std::string& ns) { onVehicleSeen(ns); };
  cb.on_map_request = [this](const MapRequest& r, const RequestId& id) { requests_.push(r, id); };
  cb.on_shard_alive = [this](const std::string& shard) { shards_.alive(shard); };
  cb.on_shard_gone = [this](const std::string& shard) { shards_.gone(shard); };
  cb.on_snapshot = [this](VehicleSnapshot&& snapshot) { onSnapshot(std::move(snapshot)); };
  edge_ = make_edge ? make_edge(config_, std::move(cb)) : makeDdsFleetEdge(config_, std::move(cb));
}

FleetService::~FleetService() {
  stop();
  std::unique_lock<std::shared_mutex> lock(vehicles_mutex_);
  for (auto& [ns, v] : vehicles_) v->takeEdge().reset();  // vehicle readers first
  edge_.reset();
}

std::string FleetService::mapSummary() const { return describeMap(maps_.current()); }

void FleetService::start() {
  started_ = live_changed_ = Clock::now();
  running_ = true;
  scheduler_.start();
  housekeeping_ = std::thread([this] { housekeepingLoop(); });
  // load_map swaps the one map; every session takes it at its next frame.
  map_thread_ = std::thread([this] {
    mapLoop(requests_, running_, config_, maps_, fleet_stats_,
            [this](const RequestId& id, const MapReply& r, std::chrono::milliseconds wait) {
              edge_->sendReply(id, r, wait);
            });
  });
}

void FleetService::stop() {
  if (!running_.exchange(false)) return;
  requests_.wake();
  if (housekeeping_.joinable()) housekeeping_.join();
  if (map_thread_.joinable()) map_thread_.join();
  scheduler_.stop();
}

std::vector<std::string> FleetService::vehicles() const {
  std::shared_lock<std::shared_mutex> lock(vehicles_mutex_);
  std::vector<std::string> out;
  for (const auto& [ns, v] : vehicles_) out.push_back(ns);
  return out;
}

const ServiceStats* FleetService::vehicleStats(const std::string& ns) const {
  std::shared_lock<std::shared_mutex> lock(vehicles_mutex_);
  const auto it = vehicles_.find(ns);
  return it == vehicles_.end() ? nullptr : &it->second->session->stats();
}

void FleetService::onVehicleSeen(const std::string& ns) {
  std::lock_guard<std::mutex> lock(seen_mutex_);
  // Bounded: a flood of namespaces announced between two housekeeping passes (100 ms)
  // beyond twice max_vehicles is refused here, counted like any other refusal.
  if (seen_.size() < config_.fleet.max_vehicles * 2 || seen_.count(ns) > 0) {
    seen_.insert(ns);
  } else {
    counters_.vehicles_refused++;
  }
}

void FleetService::process(const std::string& ns, QueuedFrame&& frame) {
  Vehicle* v = nullptr;
  {
    std::shared_lock<std::shared_mutex> lock(vehicles_mutex_);
    const auto it = vehicles_.find(ns);
    if (it == vehicles_.end()) return;
    v = it->second.get();  // stays until scheduler_.remove(ns) has returned
  }
  if (v->first_frame.exchange(false)) warmStart(ns, *v, frame.frame.stamp);
  const std::uint64_t before = v->session->stats().frames_processed;
  v->session->process(std::move(frame), maps_.current(), running_);
  counters_.frames_processed += v->session->stats().frames_processed - before;
}

void FleetService::admitPending() {
  std::set<std::string> seen;
  {
    std::lock_guard<std::mutex> lock(seen_mutex_);
    seen.swap(seen_);
  }
  for (const auto& ns : seen) {
    if (known_.count(ns) > 0) continue;
    if (!admitsVehicle(config_.fleet, ns) || known_.size() >= kKnownPerServed * config_.fleet.max_vehicles) {
      counters_.vehicles_refused++;
      continue;
    }
    known_.insert(ns);
  }
}

void FleetService::admit(const std::string& ns) {
  {
    std::shared_lock<std::shared_mutex> lock(vehicles_mutex_);
    if (vehicles_.count(ns) > 0) return;
    if (vehicles_.size() >= config_.fleet.max_vehicles) {
      known_.erase(ns);  // refused as before shards: ignored until discovered again
      counters_.vehicles_refused++;
      return;
    }
  }
  auto v = std::make_unique<Vehicle>();
  v->session = std::make_unique<VehicleSession>(config_, *v);
  Vehicle* raw = v.get();
  {
    std::unique_lock<std::shared_mutex> lock(vehicles_mutex_);
    vehicles_.emplace(ns, std::move(v));
  }
  VehicleCallbacks cb;
  cb.on_odometry = [raw](const core::StampedPose& p) { raw->session->onOdometry(p); };
  cb.on_initial_pose = [raw](const InitialPoseRequest& r) { raw->session->onInitialPose(r); };
  cb.on_odometry_lost = [raw](std::uint64_t n) { raw->session->stats().odometry_lost_in_transit += n; };
  cb.on_detections_lost = [raw](std::uint64_t n) { raw->session->stats().frames_lost_in_transit += n; };
  cb.on_detections = [this, raw, ns](core::DetectionFrame&& f) {
    if (scheduler_.push(ns, raw->session->receive(std::move(f)))) {
      raw->session->stats().drop(DropReason::QueueOverflow);
    }
  };
  auto edge = edge_->addVehicle(ns, std::move(cb));
  {
    std::lock_guard<std::mutex> lock(raw->edge_mutex);
    raw->edge = std::move(edge);
  }
  counters_.vehicles_admitted++;
}

std::unique_ptr<FleetService::Vehicle> FleetService::removeVehicle(const std::string& ns) {
  std::unique_ptr<Vehicle> v;
  {
    std::unique_lock<std::shared_mutex> lock(vehicles_mutex_);
    const auto it = vehicles_.find(ns);
    if (it == vehicles_.end()) return v;
    v = std::move(it->second);
    vehicles_.erase(it);
  }
  scheduler_.remove(ns);  // waits for a frame of it still running (process() skips it now)
  v->takeEdge().reset();  // its readers and writers are deleted: no more callbacks
  scheduler_.remove(ns);  // a frame that came in meanwhile
  return v;
}

void FleetService::retireIdle() {
  const double now = wallSeconds();
  std::vector<std::string> idle;
  {
    std::shared_lock<std::shared_mutex> lock(vehicles_mutex_);
    for (const auto& [ns, v] : vehicles_) {
      const double last = std::max(v->session->lastDetectionWall(), v->session->lastOdometryWall());
      if (now - last > config_.fleet.idle_timeout_s) idle.push_back(ns);
    }
  }
  for (const auto& ns : idle) {
    if (!removeVehicle(ns)) continue;
    known_.erase(ns);  // known again when discovered again
    counters_.vehicles_retired++;
  }
}

void FleetService::publishDiagnostics() {
  const double now = wallSeconds();
  const auto map = maps_.current();
  std::vector<DiagnosticsReport> reports;
  std::uint64_t processed = 0, dropped = 0;
  {
    std::shared_lock<std::shared_mutex> lock(vehicles_mutex_);
    for (const auto& [ns, v] : vehicles_) {
      const VehicleSession& s = *v->session;
      DiagnosticsInput in;
      in.stamp = systemSeconds();
      in.hardware_id = "lanegeo" + ns;
      in.map = map;
      in.health = serviceHealth(map != nullptr, now - s.lastOdometryWall(), config_.odometry.timeout_s,
                                now - s.lastDetectionWall(), config_.detections.timeout_s, s.lastState(),
                                s.lastReason());
      in.stats = &s.stats();
      in.queue_depth = scheduler_.queued(ns);
      in.odometry_buffered = s.odometryBuffered();
      reports.push_back(diagnosticsReport(in));
      processed += s.stats().frames_processed;
      dropped += s.stats().droppedTotal();
    }
  }
  const std::size_t served = reports.size();
  DiagnosticsReport fleet;
  fleet.stamp = systemSeconds();
  fleet.name = "lanegeo: fleet";
  fleet.hardware_id = "lanegeo" + config_.ns;
  fleet.level = map ? 0 : 1;
  fleet.message = std::to_string(served) + " vehicles" + (map ? "" : ", no map loaded");
  fleet.values = {{"vehicles", std::to_string(served)},
                  {"vehicles_admitted", std::to_string(counters_.vehicles_admitted.load())},
                  {"vehicles_retired", std::to_string(counters_.vehicles_retired.load())},
                  {"vehicles_refused", std::to_string(counters_.vehicles_refused.load())},
                  {"workers", std::to_string(scheduler_.workerCount())},
                  {"fleet_frames_processed", std::to_string(processed)},
                  {"fleet_frames_dropped", std::to_string(dropped)},
                  {"map_path", map ? map->path : ""},
                  {"map_requests", std::to_string(fleet_stats_.map_requests.load())},
                  {"map_requests_failed", std::to_string(fleet_stats_.map_requests_failed.load())}};
  addShardValues(fleet);
  reports.push_back(std::move(fleet));
  edge_->publishDiagnostics(reports);
}

void FleetService::housekeepingLoop() {
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(config_.diagnostics_period_s));
  const auto snapshot_period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(config_.fleet.snapshot_period_s));
  auto next_diagnostics = Clock::now() + period;
  auto next_snapshots = Clock::now() + snapshot_period;
  while (running_) {
    std::this_thread::sleep_for(kPollPeriod);
    admitPending();
    retireIdle();
    rebalance();
    if (Clock::now() >= next_snapshots) {
      next_snapshots += snapshot_period;
      publishSnapshots();
    }
    if (Clock::now() >= next_diagnostics) {
      next_diagnostics += period;
      publishDiagnostics();
      publishFleetStatus();
    }
  }
}

}  // namespace lanegeo::service
