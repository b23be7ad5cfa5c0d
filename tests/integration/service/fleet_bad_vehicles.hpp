// Misbehaving vehicles of a fleet test, driven from the test process (issue 11): a flooder,
// a vehicle with NaN poses and points, namespaces announced that never send a sample, and
// datasets whose clocks are off. Each vehicle is a cli::ServiceLink (the client's own
// endpoints) under its namespace on one shared participant, sending on a thread of its own.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "dds_service_link.hpp"
#include "lanegeo/dds/participant.hpp"
#include "lanegeo/dds/topics.hpp"

namespace lanegeo::test {

/// Copies dataset `from` to `to` with the odometry and ground-truth stamps moved by
/// `odometry_offset_s` and the detection stamps by `detections_offset_s` (a clock that is off).
void writeShiftedDataset(const std::string& from, const std::string& to, double odometry_offset_s,
                         double detections_offset_s);

/// What the bad vehicles sent (written by their threads, read after join()).
struct BadVehicleCounts {
  std::uint64_t flood_frames = 0;
  std::uint64_t nan_frames = 0;    // frames of the NaN vehicle
  std::uint64_t nan_odometry = 0;  // its odometry poses with a NaN x
  std::uint64_t nan_points = 0;    // its detection points with NaN coordinates
  std::string errors;              // a vehicle the service did not match (it sent nothing)
};

class BadVehicles {
 public:
  /// Input writers of `reliability` (as the service's readers: a reliable reader matches
  /// no best-effort writer).
  BadVehicles(std::uint32_t domain, dds::Reliability reliability);
  ~BadVehicles();  // joins
  BadVehicles(const BadVehicles&) = delete;
  BadVehicles& operator=(const BadVehicles&) = delete;

  /// Parked at the first odometry pose of `dataset`: its first frame's detections `hz`
  /// times a second (stamps 1/hz apart) for `duration`, starting `delay` after the service
  /// matched; its odometry (the same pose) every 10 ms of stamps.
  void startFlooder(const std::string& dataset, const std::string& ns, std::chrono::milliseconds delay, double hz,
                    std::chrono::milliseconds duration);
  /// The first `frames` frames of `dataset` at real time, the odometry up to each frame and
  /// one past, with every 3rd odometry pose's x NaN and, in every 4th frame, one NaN point
  /// appended to each marking plus a marking of two NaN points.
  void startNanVehicle(const std::string& dataset, const std::string& ns, int frames);
  /// Waits for every vehicle's thread; what they sent.
  BadVehicleCounts join();

 private:
  cli::ServiceLink& addLink(const std::string& ns);
  /// Waits for the service to match `link`; false (the error noted) when it did not.
  bool matched(cli::ServiceLink& link, const std::string& who);

  std::uint32_t domain_;
  dds::Reliability reliability_;
  std::unique_ptr<dds::Participant> participant_;
  std::vector<std::unique_ptr<cli::ServiceLink>> links_;  // before the threads: they use them
  std::vector<std::thread> threads_;
  std::mutex error_mutex_;
  BadVehicleCounts counts_;
};

/// `count` namespaces <prefix>0 .. <prefix><count-1> announced: a LaneMarkingArray writer on
/// each one's lane_markings topic, never a sample, all on one participant (created by the
/// constructor, deleted by the destructor).
class GhostAnnouncer {
 public:
  GhostAnnouncer(std::uint32_t domain, const std::string& prefix, int count);
  ~GhostAnnouncer();
  GhostAnnouncer(const GhostAnnouncer&) = delete;
  GhostAnnouncer& operator=(const GhostAnnouncer&) = delete;

 private:
  std::unique_ptr<dds::Participant> participant_;
};

}  // namespace lanegeo::test
