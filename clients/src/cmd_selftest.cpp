// `lanegeo selftest`: a DDS round trip of generated lane-marking detections and a
// geo-referenced pose between two participants of this process, over the configured
// profile (loopback by default). Tells in a second whether DDS works on this host.
#include <chrono>
#include <cmath>
#include <iostream>

#include "commands.hpp"
#include "geometry_msgs/msg/PoseWithCovarianceStampedPubSubTypes.h"
#include "lanegeo/dds/convert.hpp"
#include "lanegeo/dds/participant.hpp"
#include "lanegeo/dds/topics.hpp"
#include "lanegeo/dds/wait.hpp"
#include "lanegeo_msgs/msg/LaneMarkingArrayPubSubTypes.h"

namespace lanegeo::cli {

namespace {

namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;
constexpr std::chrono::seconds kTimeout{10};

/// Four lane lines of a straight two-lane-per-direction road, 150 points each (0.2 m).
core::DetectionFrame generatedDetections() {
  core::DetectionFrame f;
  f.stamp = 1700000000.1;
  for (int line = 0; line < 4; ++line) {
    core::DetectedMarking m;
    m.type = line == 1 || line == 2 ? core::MarkingType::Dashed : core::MarkingType::Solid;
    m.confidence = 0.9F;
    for (int i = 0; i < 150; ++i) {
      const double x = 3.0 + 0.2 * i;
      m.points.emplace_back(x, -5.25 + 3.5 * line + 0.002 * x * x);
    }
    f.markings.push_back(m);
  }
  return f;
}

template <class PubSubType, class Msg>
double roundTripMs(dds::Participant& tx, dds::Participant& rx, const std::string& topic,
                   Msg sent, Msg& received) {
  auto& reader = rx.createReader(rx.topic<PubSubType>(topic), dds::readerQos(dds::Reliability::Reliable, 10));
  auto& writer = tx.createWriter(tx.topic<PubSubType>(topic), dds::writerQos(dds::Reliability::Reliable, 10));
  if (!dds::waitForMatch(writer, 1, kTimeout) || !dds::waitForMatch(reader, 1, kTimeout)) {
    throw std::runtime_error(topic + ": no reader matched within 10 s (discovery failed)");
  }
  const auto t0 = Clock::now();
  writer.write(&sent);
  if (!dds::takeOne(reader, received, kTimeout)) {
    throw std::runtime_error(topic + ": sample not received within 10 s");
  }
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

int runSelftest(const std::string& profile, std::uint32_t domain) {
  dds::disableIntraprocessDelivery();
  dds::ParticipantOptions options;
  options.profile_file = profile;
  options.domain_id = domain;
  options.name = "lanegeo_selftest_tx";
  dds::Participant tx(options);
  options.name = "lanegeo_selftest_rx";
  dds::Participant rx(options);
  std::cout << "DDS self-test: domain " << domain << ", profile " << tx.profilePath() << "\n";

  const core::DetectionFrame frame = generatedDetections();
  lanegeo_msgs::msg::LaneMarkingArray got_markings;
  const double ms_markings = roundTripMs<lanegeo_msgs::msg::LaneMarkingArrayPubSubType>(
      tx, rx, "rt/lane_markings", dds::toMsg(frame), got_markings);
  const core::DetectionFrame back = dds::fromMsg(got_markings);
  std::size_t points = 0, equal = 0;
  for (std::size_t m = 0; m < frame.markings.size() && m < back.markings.size(); ++m) {
    for (std::size_t i = 0; i < frame.markings[m].points.size(); ++i, ++points) {
      equal += i < back.markings[m].points.size() &&
               back.markings[m].points[i] == frame.markings[m].points[i];
    }
  }
  std::cout << "  lane_markings        " << back.markings.size() << " markings, " << equal << "/"
            << points << " points identical, " << ms_markings << " ms\n";

  Eigen::Matrix3d cov = Eigen::Vector3d(0.01, 0.02, 0.0003).asDiagonal();
  const core::StampedPose pose{frame.stamp, {512.25, -3.5, 0.25}};
  geometry_msgs::msg::PoseWithCovarianceStamped got_pose;
  const double ms_pose = roundTripMs<geometry_msgs::msg::PoseWithCovarianceStampedPubSubType>(
      tx, rx, "rt/georeferenced_pose", dds::toPoseMsg(pose, cov, "map"), got_pose);
  Eigen::Matrix3d got_cov;
  const core::StampedPose p = dds::fromPoseMsg(got_pose, &got_cov);
  const bool pose_ok = p.pose.x == pose.pose.x && p.pose.y == pose.pose.y &&
                       std::abs(p.pose.yaw - pose.pose.yaw) < 1e-12 && got_cov == cov;
  std::cout << "  georeferenced_pose   (" << p.pose.x << ", " << p.pose.y << ", " << p.pose.yaw
            << " rad) " << (pose_ok ? "identical" : "DIFFERENT") << ", " << ms_pose << " ms\n";
  const bool ok = pose_ok && equal == points && back.markings.size() == frame.markings.size();
  std::cout << (ok ? "DDS self-test passed\n" : "DDS self-test FAILED\n");
  return ok ? 0 : 1;
}

}  // namespace

void addSelftestCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "selftest", "DDS round trip of generated detections and a pose inside this process");
  auto profile = std::make_shared<std::string>();
  auto domain = std::make_shared<std::uint32_t>(0);
  cmd->add_option("--dds-profile", *profile, "Fast DDS XML profile (default: loopback only)");
  cmd->add_option("--domain", *domain, "DDS domain id")->check(CLI::Range(0, 232));
  cmd->callback([profile, domain] { throw CliExit{runSelftest(*profile, *domain)}; });
}

}  // namespace lanegeo::cli
