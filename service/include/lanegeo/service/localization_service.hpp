// lanegeo-service's core loop, DDS on the edges:
//   listeners -> OdometryBuffer / FrameQueue / map requests (copies only)
//   worker thread: frame -> prior at its stamp -> Localizer::process -> pose + status
//   map thread: load_map requests -> load, swap atomically, reply
//   diagnostics thread: /diagnostics every diagnostics_period_s (and a status when idle)
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>

#include "lanegeo/core/localizer.hpp"
#include "lanegeo/service/frame_queue.hpp"
#include "lanegeo/service/map_store.hpp"
#include "lanegeo/service/odometry_buffer.hpp"
#include "lanegeo/service/service_config.hpp"
#include "lanegeo/service/service_node.hpp"
#include "lanegeo/service/service_stats.hpp"

namespace lanegeo::service {

class LocalizationService {
 public:
  /// Creates the DDS entities and loads the start-up map (if configured). Throws
  /// dds::DdsError or std::runtime_error on a start-up failure.
  explicit LocalizationService(ServiceConfig config);
  ~LocalizationService();

  /// Starts the worker, map and diagnostics threads.
  void start();
  /// Drains the frames already queued, stops the threads. Idempotent.
  void stop();

  const ServiceStats& stats() const { return stats_; }
  const std::string& profilePath() const { return node_->profilePath(); }
  /// A one-line summary of the start-up map, or why there is none.
  std::string mapSummary() const;

 private:
  struct PendingRequest {
    MapRequest request;
    RequestId id;
  };
  void onOdometry(const core::StampedPose& pose);
  void onDetections(io::DetectionFrame&& frame);
  void onMapRequest(const MapRequest& request, const RequestId& id);
  void workerLoop();
  void processFrame(QueuedFrame&& queued);
  void mapLoop();
  void diagnosticsLoop();
  Prior waitForPrior(double stamp);
  void publishDropped(const io::DetectionFrame& frame, DropReason reason);

  ServiceConfig config_;
  ServiceStats stats_;
  OdometryBuffer odometry_;
  FrameQueue frames_;
  MapStore maps_;
  core::Localizer localizer_;  // worker thread only
  std::shared_ptr<const LoadedMap> localizer_map_;  // worker thread only
  std::unique_ptr<ServiceNode> node_;

  std::mutex requests_mutex_;
  std::condition_variable requests_cv_;
  std::deque<PendingRequest> requests_;

  std::atomic<bool> running_{false};
  std::atomic<double> last_detection_wall_s_{0.0};
  std::atomic<double> last_odometry_wall_s_{0.0};
  std::atomic<double> last_status_wall_s_{0.0};
  std::atomic<std::uint8_t> last_state_{0};
  std::mutex reason_mutex_;
  std::string last_reason_;
  std::thread worker_, map_thread_, diagnostics_thread_;
};

}  // namespace lanegeo::service
