// ROS 2 name resolution (ros_names.hpp) against hand-written expectations: what rcl gives
// for the same node, namespace and rules (rcl_expand_topic_name, rcl_remap_topic_name).
#include <gtest/gtest.h>

#include <stdexcept>

#include "lanegeo/dds/ros_names.hpp"

namespace lanegeo::dds {
namespace {

TEST(RosNames, RelativeAbsoluteAndPrivateNames) {
  const std::string node = "lanegeo_service";
  EXPECT_EQ(expandTopicName("odometry", "", node), "/odometry");
  EXPECT_EQ(expandTopicName("odometry", "/car7", node), "/car7/odometry");
  EXPECT_EQ(expandTopicName("lanegeo/status", "/fleet/car7", node), "/fleet/car7/lanegeo/status");
  EXPECT_EQ(expandTopicName("/diagnostics", "/car7", node), "/diagnostics");
  EXPECT_EQ(expandTopicName("/tf", "/car7", node), "/tf");
  EXPECT_EQ(expandTopicName("~", "/car7", node), "/car7/lanegeo_service");
  EXPECT_EQ(expandTopicName("~/markers", "/car7", node), "/car7/lanegeo_service/markers");
  EXPECT_EQ(expandTopicName("~/markers", "", node), "/lanegeo_service/markers");
  EXPECT_EQ(expandTopicName("{node}/pose", "/car7", node), "/car7/lanegeo_service/pose");
  EXPECT_EQ(expandTopicName("/{ns}/pose", "/fleet/car7", node), "/fleet/car7/pose");
  EXPECT_EQ(expandTopicName("/x/{namespace}", "/a", node), "/x/a");
}

TEST(RosNames, InvalidNamesAreRefusedWithTheReason) {
  for (const char* bad : {"", "/", "a//b", "a/", "7up", "a/7up", "a~", "~x", "a b", "a-b", "{foo}/x", "{ns",
                          "x}"}) {
    EXPECT_FALSE(topicNameProblem(bad).empty()) << "'" << bad << "'";
    EXPECT_THROW(expandTopicName(bad, "/car7", "n"), std::invalid_argument) << "'" << bad << "'";
  }
  EXPECT_EQ(topicNameProblem("lanegeo/status"), "");
  EXPECT_EQ(topicNameProblem("~/a_1/b2"), "");
  // {ns} at the root substitutes nothing: "/{ns}/x" becomes "//x".
  EXPECT_THROW(expandTopicName("/{ns}/x", "", "n"), std::invalid_argument);
  EXPECT_EQ(nodeNameProblem("lanegeo_service"), "");
  EXPECT_FALSE(nodeNameProblem("1node").empty());
  EXPECT_FALSE(nodeNameProblem("a/b").empty());
}

TEST(RosNames, RemapRulesMatchTheExpandedNameAndReplaceOnce) {
  const std::string node = "lanegeo_service";
  const std::vector<RemapRule> rules = {parseRemapRule("odometry:=/gnss/odom"),
                                        parseRemapRule("/car7/lane_markings:=detections"),
                                        parseRemapRule("/tf:=tf"),
                                        parseRemapRule("other_node:georeferenced_pose:=/x"),
                                        parseRemapRule("lanegeo_service:lanegeo/status:=~/status"),
                                        parseRemapRule("/gnss/odom:=/never")};
  // Relative FROM expands in the node's namespace; TO absolute.
  EXPECT_EQ(resolveTopicName("odometry", "/car7", node, rules), "/gnss/odom");
  // Absolute FROM; TO relative to the namespace.
  EXPECT_EQ(resolveTopicName("lane_markings", "/car7", node, rules), "/car7/detections");
  EXPECT_EQ(resolveTopicName("lane_markings", "/car8", node, rules), "/car8/lane_markings");
  // The multi-robot tf idiom: /tf into the namespace.
  EXPECT_EQ(resolveTopicName("/tf", "/car7", node, rules), "/car7/tf");
  // Rules of another node do not apply; rules of this node do, '~' in TO included.
  EXPECT_EQ(resolveTopicName("georeferenced_pose", "/car7", node, rules), "/car7/georeferenced_pose");
  EXPECT_EQ(resolveTopicName("lanegeo/status", "/car7", node, rules), "/car7/lanegeo_service/status");
  // No chaining: odometry -> /gnss/odom is final, although a rule maps /gnss/odom on.
  EXPECT_EQ(resolveTopicName("/gnss/odom", "", node, rules), "/never");
  // Without rules: expansion only.
  EXPECT_EQ(resolveTopicName("initialpose", "/car7", node, {}), "/car7/initialpose");
}

TEST(RosNames, FirstMatchingRuleWins) {
  const std::vector<RemapRule> rules = {parseRemapRule("odometry:=a"), parseRemapRule("/odometry:=b")};
  EXPECT_EQ(resolveTopicName("odometry", "", "n", rules), "/a");
}

TEST(RosNames, ParsesRuleForms) {
  const RemapRule plain = parseRemapRule("odometry:=/gnss/odom");
  EXPECT_EQ(plain.node, "");
  EXPECT_EQ(plain.from, "odometry");
  EXPECT_EQ(plain.to, "/gnss/odom");
  const RemapRule scoped = parseRemapRule("lanegeo_service:tf:=/tf_lanegeo");
  EXPECT_EQ(scoped.node, "lanegeo_service");
  EXPECT_EQ(scoped.from, "tf");
  EXPECT_EQ(parseRemapRule("__ns:=/car7").from, "__ns");
  EXPECT_EQ(parseRemapRule("__name:=loc").from, "__node");
  EXPECT_EQ(parseRemapRule("__node:=loc").to, "loc");
  for (const char* bad : {"odometry", "odometry:=", ":=x", "a b:=c", "odometry:=x//y", "1n:a:=b",
                          "__node:=7"}) {
    EXPECT_THROW(parseRemapRule(bad), std::invalid_argument) << bad;
  }
}

TEST(RosNames, DdsNamesAreRmwFastrtps) {
  EXPECT_EQ(ddsTopic("/car7/odometry"), "rt/car7/odometry");
  EXPECT_EQ(ddsTopic("/tf"), "rt/tf");
  EXPECT_EQ(ddsRequestTopic("/car7/load_map"), "rq/car7/load_mapRequest");
  EXPECT_EQ(ddsReplyTopic("/load_map"), "rr/load_mapReply");
}

}  // namespace
}  // namespace lanegeo::dds
