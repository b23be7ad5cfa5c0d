#include "fleet_bad_vehicles.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "lanegeo/dds/topics.hpp"
#include "lanegeo/io/dataset.hpp"
#include "lanegeo/io/detection_writer.hpp"
#include "lanegeo/io/tum.hpp"
#include "lanegeo_msgs/msg/LaneMarkingArrayPubSubTypes.h"
#include "service_test_support.hpp"

namespace lanegeo::test {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr std::chrono::seconds kDiscoveryTimeout{30};

void shiftTum(const std::string& path, double offset_s) {
  auto poses = io::readTum(path);
  for (auto& p : poses) p.stamp += offset_s;
  io::writeTum(path, poses);
}

std::vector<io::DetectionFrame> readFrames(const io::Dataset& ds, std::size_t max_frames) {
  io::DetectionReader reader = io::openDetections(ds);
  std::vector<io::DetectionFrame> frames;
  io::DetectionFrame f;
  while (frames.size() < max_frames && reader.next(f)) frames.push_back(f);
  if (frames.empty()) throw std::runtime_error(ds.directory + ": no detection frames");
  return frames;
}

Clock::duration seconds(double s) { return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s)); }

}  // namespace

void writeShiftedDataset(const std::string& from, const std::string& to, double odometry_offset_s,
                         double detections_offset_s) {
  fs::copy(from, to, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  const io::Dataset ds = io::openDataset(to);
  shiftTum(ds.odometry_path, odometry_offset_s);
  if (ds.groundtruth_path) shiftTum(*ds.groundtruth_path, odometry_offset_s);
  const std::vector<io::DetectionFrame> frames = readFrames(ds, std::numeric_limits<std::size_t>::max());
  io::DetectionWriter out(ds.detections_path);
  for (io::DetectionFrame f : frames) {
    f.stamp += detections_offset_s;
    out.write(f);
  }
  out.close();
}

BadVehicles::BadVehicles(std::uint32_t domain, dds::Reliability reliability)
    : domain_(domain), reliability_(reliability) {
  cli::DdsClientOptions o;
  o.domain_id = domain;
  o.profile_file = loopbackProfile();
  participant_ = cli::makeClientParticipant(o, "lanegeo_test_bad_vehicles");
}

BadVehicles::~BadVehicles() {
  join();
  links_.clear();  // before the participant
}

bool BadVehicles::matched(cli::ServiceLink& link, const std::string& who) {
  try {
    link.waitForService(kDiscoveryTimeout);
    return true;
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> lock(error_mutex_);
    counts_.errors += who + ": " + e.what() + "\n";
    return false;
  }
}

cli::ServiceLink& BadVehicles::addLink(const std::string& ns) {
  cli::DdsClientOptions o;
  o.domain_id = domain_;
  o.profile_file = loopbackProfile();
  o.ros_namespace = ns;
  links_.push_back(std::make_unique<cli::ServiceLink>(*participant_, o, reliability_));
  return *links_.back();
}

void BadVehicles::startFlooder(const std::string& dataset, const std::string& ns, std::chrono::milliseconds delay,
                               double hz, std::chrono::milliseconds duration) {
  const io::Dataset ds = io::openDataset(dataset);
  const core::StampedPose parked = io::readTum(ds.odometry_path).front();
  const io::DetectionFrame seen = readFrames(ds, 1).front();
  cli::ServiceLink& link = addLink(ns);
  const auto frames = static_cast<std::uint64_t>(std::llround(hz * std::chrono::duration<double>(duration).count()));
  threads_.emplace_back([this, &link, parked, seen, delay, hz, frames] {
    if (!matched(link, "flooder")) return;
    const auto start = Clock::now() + delay;
    double odometry_stamp = parked.stamp;
    for (std::uint64_t i = 0; i < frames; ++i) {
      std::this_thread::sleep_until(start + seconds(static_cast<double>(i) / hz));
      io::DetectionFrame f = seen;
      f.stamp = seen.stamp + static_cast<double>(i) / hz;
      while (odometry_stamp <= f.stamp + 0.01) {  // the same pose, every 10 ms of stamps, one ahead
        link.publishOdometry(core::StampedPose{odometry_stamp, parked.pose});
        odometry_stamp += 0.01;
      }
      counts_.flood_frames += link.publishFrame(f) ? 1 : 0;
    }
  });
}

void BadVehicles::startNanVehicle(const std::string& dataset, const std::string& ns, int frame_count) {
  const io::Dataset ds = io::openDataset(dataset);
  auto odometry = io::readTumRecords(ds.odometry_path);
  auto frames = readFrames(ds, static_cast<std::size_t>(frame_count));
  for (std::size_t j = 2; j < odometry.size(); j += 3) odometry[j].x = kNan;
  for (std::size_t i = 3; i < frames.size(); i += 4) {
    for (auto& m : frames[i].markings) m.points.emplace_back(kNan, 1.0);
    core::DetectedMarking all_nan;
    all_nan.points = {{kNan, kNan}, {kNan, 2.0}};
    counts_.nan_points += frames[i].markings.size() + 2;
    frames[i].markings.push_back(all_nan);
  }
  cli::ServiceLink& link = addLink(ns);
  threads_.emplace_back([this, &link, odometry = std::move(odometry), frames = std::move(frames)] {
    if (!matched(link, "NaN vehicle")) return;
    const auto start = Clock::now();
    std::size_t next = 0;
    for (const auto& f : frames) {
      std::this_thread::sleep_until(start + seconds(f.stamp - frames.front().stamp));
      auto send = [&](const io::TumRecord& r) {
        if (link.publishOdometry(r) && std::isnan(r.x)) counts_.nan_odometry++;
      };
      while (next < odometry.size() && odometry[next].stamp <= f.stamp) send(odometry[next++]);
      if (next < odometry.size()) send(odometry[next++]);
      counts_.nan_frames += link.publishFrame(f) ? 1 : 0;
    }
  });
}

BadVehicleCounts BadVehicles::join() {
  for (auto& t : threads_) {
    if (t.joinable()) t.join();
  }
  return counts_;
}

GhostAnnouncer::GhostAnnouncer(std::uint32_t domain, const std::string& prefix, int count) {
  dds::ParticipantOptions o;
  o.profile_file = loopbackProfile();
  o.domain_id = domain;
  o.name = "lanegeo_test_ghosts";
  participant_ = std::make_unique<dds::Participant>(o);
  auto qos = dds::writerQos(dds::Reliability::BestEffort, 1);
  qos.endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE;
  for (int k = 0; k < count; ++k) {
    const std::string topic = dds::topicName("/" + prefix + std::to_string(k), dds::names::kLaneMarkings);
    participant_->createWriter(participant_->topic<lanegeo_msgs::msg::LaneMarkingArrayPubSubType>(topic), qos);
  }
}

GhostAnnouncer::~GhostAnnouncer() = default;

}  // namespace lanegeo::test
