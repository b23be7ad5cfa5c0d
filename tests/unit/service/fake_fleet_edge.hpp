// A FleetEdge without a network for the fleet service's unit tests: one FakeEdge per
// vehicle (kept after the vehicle's entities are deleted, which it counts), the snapshots
// published, and the callbacks the service gave it.
#pragma once

#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "fake_edge.hpp"
#include "lanegeo/service/fleet_edge.hpp"

namespace lanegeo::test {

/// Closed when a vehicle's entities are deleted: from then on its callbacks do nothing, as
/// a deleted DDS reader calls no listener (one in progress finishes first). Without it a
/// test calling a retired vehicle's callback used the service's freed Vehicle (UBSan in
/// test_fleet_service under make test-asan).
struct CallbackGate {
  std::mutex mutex;
  bool open = true;
  template <class Fn>
  static Fn guard(const std::shared_ptr<CallbackGate>& gate, Fn fn) {
    return [gate, fn](auto&&... args) {
      std::lock_guard<std::mutex> lock(gate->mutex);
      if (gate->open && fn) fn(std::forward<decltype(args)>(args)...);
    };
  }
  void close() {
    std::lock_guard<std::mutex> lock(mutex);
    open = false;
  }
};

/// One vehicle's entities: a FakeEdge for what it publishes; counts its deletion.
struct FakeVehicle : service::SessionOutput {
  FakeVehicle(FakeEdge& out, std::atomic<int>& deleted, std::shared_ptr<CallbackGate> gate)
      : out_(out), deleted_(deleted), gate_(std::move(gate)) {}
  ~FakeVehicle() override {
    gate_->close();
    deleted_++;
  }
  void publishPose(const core::Estimate& e) override { out_.publishPose(e); }
  void publishStatus(const service::StatusReport& s) override { out_.publishStatus(s); }
  void publishTransform(const service::TransformReport& t) override { out_.publishTransform(t); }
  void publishMarkers(const service::MarkerReport& m) override { out_.publishMarkers(m); }
  FakeEdge& out_;
  std::atomic<int>& deleted_;
  std::shared_ptr<CallbackGate> gate_;
};

class FakeFleetEdge : public service::FleetEdge {
 public:
  explicit FakeFleetEdge(service::FleetCallbacks fleet_cb) : callbacks(std::move(fleet_cb)) {}
  std::unique_ptr<service::SessionOutput> addVehicle(const std::string& ns, service::VehicleCallbacks cb) override {
    std::lock_guard<std::mutex> lock(mutex);
    auto& v = vehicles[ns];
    if (!v)
      v = std::make_unique<FakeEdge>(
          service::EdgeCallbacks{cb.on_odometry, cb.on_detections, {}, cb.on_initial_pose, {}, {}});
    auto gate = std::make_shared<CallbackGate>();
    v->callbacks.on_odometry = CallbackGate::guard(gate, cb.on_odometry);
    v->callbacks.on_detections = CallbackGate::guard(gate, cb.on_detections);
    v->callbacks.on_initial_pose = CallbackGate::guard(gate, cb.on_initial_pose);
    return std::make_unique<FakeVehicle>(*v, deleted, gate);
  }
  void publishDiagnostics(const std::vector<service::DiagnosticsReport>&) override {}
  void publishSnapshot(const service::VehicleSnapshot& s) override {
    std::lock_guard<std::mutex> lock(mutex);
    snapshots.push_back(s);
  }
  void publishFleetStatus(const service::ShardStatusReport& s) override {
    std::lock_guard<std::mutex> lock(mutex);
    fleet_status.push_back(s);
  }
  bool sendReply(const service::RequestId&, const service::MapReply&, std::chrono::milliseconds) override {
    return true;
  }
  std::string describe() const override { return "fake fleet edge"; }
  FakeEdge* vehicle(const std::string& ns) {
    std::lock_guard<std::mutex> lock(mutex);
    const auto it = vehicles.find(ns);
    return it == vehicles.end() ? nullptr : it->second.get();
  }

  service::FleetCallbacks callbacks;
  std::mutex mutex;
  std::map<std::string, std::unique_ptr<FakeEdge>> vehicles;
  std::vector<service::VehicleSnapshot> snapshots;  // published, in order
  std::vector<service::ShardStatusReport> fleet_status;  // lanegeo/fleet/status, in order
  std::atomic<int> deleted{0};
};

/// A FleetService edge factory making a FakeFleetEdge, whose address goes to `edge`.
inline service::FleetEdgeFactory fakeFleetEdgeInto(FakeFleetEdge*& edge) {
  return [&edge](const service::ServiceConfig&, service::FleetCallbacks cb) {
    auto e = std::make_unique<FakeFleetEdge>(std::move(cb));
    edge = e.get();
    return e;
  };
}

/// Polls `done` every 10 ms for at most `timeout`.
template <class Done>
bool eventually(Done done, std::chrono::milliseconds timeout = std::chrono::seconds(20)) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

}  // namespace lanegeo::test
