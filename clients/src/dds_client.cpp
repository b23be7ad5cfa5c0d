#include "dds_client.hpp"

#include "lanegeo/dds/convert.hpp"
#include "lanegeo/dds/ros_names.hpp"
#include "lanegeo/dds/topics.hpp"

namespace lanegeo::cli {

void addDdsClientOptions(CLI::App& cmd, DdsClientOptions& o) {
  cmd.add_option("--namespace", o.ros_namespace, "ROS 2 namespace of the service (default none)");
  cmd.add_option("--domain", o.domain_id, "DDS domain id (ROS_DOMAIN_ID)")
      ->check(CLI::Range(0, 232))
      ->capture_default_str();
  cmd.add_option("--dds-profile", o.profile_file,
                 "Fast DDS XML profile (default: the loopback-only profile)");
  cmd.add_option("--remap,-r", o.remaps,
                 "the service's ROS 2 remap rule FROM:=TO (as given to lanegeo-service --remap; repeatable)");
}

std::unique_ptr<dds::Participant> makeClientParticipant(const DdsClientOptions& o,
                                                        const std::string& name) {
  dds::ParticipantOptions p;
  p.profile_file = o.profile_file;
  p.domain_id = o.domain_id;
  p.name = name;
  p.wire_faults = o.wire_faults;
  return std::make_unique<dds::Participant>(p);
}

std::string serviceName(const DdsClientOptions& o, const std::string& name) {
  std::string ns = o.ros_namespace, node = "lanegeo_service";
  std::vector<dds::RemapRule> rules;
  for (const std::string& text : o.remaps) {  // as lanegeo-service applies its --remap rules
    const dds::RemapRule rule = dds::parseRemapRule(text);
    if (rule.from == "__ns" && (rule.node.empty() || rule.node == node)) ns = rule.to;
    else if (rule.from == "__node" && (rule.node.empty() || rule.node == node)) node = rule.to;
    else rules.push_back(rule);
  }
  return dds::resolveTopicName(name, dds::normaliseNamespace(ns), node, rules);
}

std::string serviceTopic(const DdsClientOptions& o, const std::string& name) {
  return dds::ddsTopic(serviceName(o, name));
}

nav_msgs::msg::Odometry toOdometryMsg(const io::TumRecord& r) {
  nav_msgs::msg::Odometry msg;
  msg.header().stamp(dds::toTimeMsg(r.stamp));
  msg.header().frame_id("map");
  msg.child_frame_id("base_link");
  msg.pose().pose().position().x(r.x);
  msg.pose().pose().position().y(r.y);
  msg.pose().pose().position().z(r.z);
  msg.pose().pose().orientation().x(r.qx);
  msg.pose().pose().orientation().y(r.qy);
  msg.pose().pose().orientation().z(r.qz);
  msg.pose().pose().orientation().w(r.qw);
  return msg;
}

nav_msgs::msg::Odometry toOdometryMsg(const core::StampedPose& pose) {
  return toOdometryMsg(io::tumRecordOf(pose));
}

std::int64_t stampKey(const builtin_interfaces::msg::Time& t) {
  return static_cast<std::int64_t>(t.sec()) * 1000000000LL + static_cast<std::int64_t>(t.nanosec());
}

std::int64_t stampKey(double stamp_s) { return stampKey(dds::toTimeMsg(stamp_s)); }

}  // namespace lanegeo::cli
