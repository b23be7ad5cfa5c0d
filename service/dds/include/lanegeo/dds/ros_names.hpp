// ROS 2 topic-name resolution, as rcl does it (rcl_expand_topic_name, rcl_remap_topic_name),
// and the DDS topic names rmw_fastrtps gives the result. Plain strings: no Fast DDS here.
//
//   expand:  "~"  -> the node's fully qualified name (namespace + "/" + node name)
//            {node}, {ns}, {namespace} -> node name, namespace (rcl's substitutions)
//            "/x" absolute; "x" -> namespace + "/x"
//   remap:   rules "FROM:=TO" (or "NODE:FROM:=TO", only for node NODE), tried in order; FROM
//            and TO are expanded like the name itself; the first rule whose expanded FROM
//            equals the expanded name replaces it by its expanded TO (applied once, no chain)
//   DDS:     topic "rt" + name; service "rq" + name + "Request" and "rr" + name + "Reply"
//
// Namespaces are given as normaliseNamespace() (topics.hpp) returns them: "" (root) or "/a/b".
#pragma once

#include <string>
#include <vector>

namespace lanegeo::dds {

struct RemapRule {
  std::string node;  // "" = every node
  std::string from;  // a topic name, or "__ns" / "__node" (the node's namespace / name)
  std::string to;
};

/// Parses "FROM:=TO" or "NODE:FROM:=TO" (`--ros-args -r` syntax); FROM and TO are checked
/// as topic names (or FROM is __ns, __node, __name). Throws std::invalid_argument naming it.
RemapRule parseRemapRule(const std::string& text);

/// "" when `name` is a valid ROS 2 topic name before expansion (tokens of [A-Za-z0-9_] not
/// starting with a digit, single '/', no trailing '/', '~' only first and followed by '/',
/// substitutions {node} {ns} {namespace}), else what is wrong.
std::string topicNameProblem(const std::string& name);
/// "" when `node` is a valid node name ([A-Za-z_][A-Za-z0-9_]*), else what is wrong.
std::string nodeNameProblem(const std::string& node);

/// The fully qualified name of `name` for node `node` in namespace `ns`. Throws
/// std::invalid_argument for an invalid name.
std::string expandTopicName(const std::string& name, const std::string& ns, const std::string& node);
/// expandTopicName, then the first rule that matches (rules of other nodes and __ns/__node
/// rules are skipped).
std::string resolveTopicName(const std::string& name, const std::string& ns, const std::string& node,
                             const std::vector<RemapRule>& rules);

/// DDS names of a fully qualified ROS 2 name ("/a/b"), as rmw_fastrtps forms them.
std::string ddsTopic(const std::string& fully_qualified);
std::string ddsRequestTopic(const std::string& fully_qualified);
std::string ddsReplyTopic(const std::string& fully_qualified);

}  // namespace lanegeo::dds
