#include "lanegeo/dds/ros_names.hpp"

#include <cctype>
#include <stdexcept>

namespace lanegeo::dds {

namespace {

bool isNameChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }
bool isDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

/// Checks the tokens between '/' of an expanded name or of the part of a name outside
/// substitutions: [A-Za-z0-9_], not starting with a digit, not empty.
std::string tokensProblem(const std::string& body) {
  std::size_t start = 0;
  for (std::size_t i = 0; i <= body.size(); ++i) {
    if (i < body.size() && body[i] != '/') continue;
    if (i == start) return i == body.size() ? "ends with '/'" : "contains an empty token ('//')";
    if (isDigit(body[start])) return "token '" + body.substr(start, i - start) + "' starts with a digit";
    start = i + 1;
  }
  return "";
}

std::string nodeFullyQualified(const std::string& ns, const std::string& node) { return ns + "/" + node; }

/// {node}, {ns}, {namespace} replaced. `name` is valid (topicNameProblem).
std::string substitute(const std::string& name, const std::string& ns, const std::string& node) {
  std::string out;
  for (std::size_t i = 0; i < name.size(); ++i) {
    if (name[i] != '{') {
      out += name[i];
      continue;
    }
    const std::size_t close = name.find('}', i);
    const std::string key = name.substr(i + 1, close - i - 1);
    if (key == "node") out += node;
    else out += ns.empty() ? std::string() : ns.substr(1);  // ns, namespace: without the leading '/'
    i = close;
  }
  return out;
}

}  // namespace

std::string topicNameProblem(const std::string& name) {
  if (name.empty()) return "is empty";
  std::string plain;  // the name with every substitution replaced by a token "x"
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if (c == '~') {
      if (i != 0) return "'~' is allowed only as the first character";
      if (name.size() > 1 && name[1] != '/') return "'~' must be followed by '/'";
      plain += "x";
      continue;
    }
    if (c == '{') {
      const std::size_t close = name.find('}', i);
      if (close == std::string::npos) return "unbalanced '{'";
      const std::string key = name.substr(i + 1, close - i - 1);
      if (key != "node" && key != "ns" && key != "namespace")
        return "unknown substitution '{" + key + "}' (known: {node}, {ns}, {namespace})";
      plain += "x";
      i = close;
      continue;
    }
    if (c == '}') return "unbalanced '}'";
    if (!isNameChar(c) && c != '/') return std::string("character '") + c + "' is not allowed";
    plain += c;
  }
  if (plain == "/") return "is only '/'";
  const std::string problem = tokensProblem(plain.front() == '/' ? plain.substr(1) : plain);
  return problem;
}

std::string nodeNameProblem(const std::string& node) {
  if (node.empty()) return "is empty";
  if (isDigit(node.front())) return "starts with a digit";
  for (const char c : node)
    if (!isNameChar(c)) return std::string("character '") + c + "' is not allowed";
  return "";
}

std::string expandTopicName(const std::string& name, const std::string& ns, const std::string& node) {
  if (const std::string why = topicNameProblem(name); !why.empty())
    throw std::invalid_argument("topic name '" + name + "' " + why);
  std::string expanded = substitute(name, ns, node);
  if (expanded.front() == '~') expanded = nodeFullyQualified(ns, node) + expanded.substr(1);
  else if (expanded.front() != '/') expanded = ns + "/" + expanded;
  // A substitution may have brought in an empty namespace ("{ns}/x" at the root).
  if (const std::string why = tokensProblem(expanded.substr(1)); !why.empty())
    throw std::invalid_argument("topic name '" + name + "' expands to '" + expanded + "', which " + why);
  return expanded;
}

std::string resolveTopicName(const std::string& name, const std::string& ns, const std::string& node,
                             const std::vector<RemapRule>& rules) {
  const std::string expanded = expandTopicName(name, ns, node);
  for (const RemapRule& r : rules) {
    if (r.from.rfind("__", 0) == 0) continue;
    if (!r.node.empty() && r.node != node) continue;
    if (expandTopicName(r.from, ns, node) == expanded) return expandTopicName(r.to, ns, node);
  }
  return expanded;
}

RemapRule parseRemapRule(const std::string& text) {
  const auto bad = [&text](const std::string& why) {
    return std::invalid_argument("remap rule '" + text + "': " + why);
  };
  const std::size_t sep = text.find(":=");
  if (sep == std::string::npos) throw bad("expected FROM:=TO");
  RemapRule r;
  std::string lhs = text.substr(0, sep);
  r.to = text.substr(sep + 2);
  if (const std::size_t colon = lhs.find(':'); colon != std::string::npos) {
    r.node = lhs.substr(0, colon);
    lhs = lhs.substr(colon + 1);
    if (const std::string why = nodeNameProblem(r.node); !why.empty()) throw bad("node name " + why);
  }
  r.from = lhs == "__name" ? "__node" : lhs;
  if (r.from == "__node") {
    if (const std::string why = nodeNameProblem(r.to); !why.empty()) throw bad("node name " + why);
    return r;
  }
  if (r.from == "__ns") return r;  // checked by normaliseNamespace where it is applied
  if (const std::string why = topicNameProblem(r.from); !why.empty()) throw bad("FROM " + why);
  if (const std::string why = topicNameProblem(r.to); !why.empty()) throw bad("TO " + why);
  return r;
}

std::string ddsTopic(const std::string& fully_qualified) { return "rt" + fully_qualified; }
std::string ddsRequestTopic(const std::string& fully_qualified) { return "rq" + fully_qualified + "Request"; }
std::string ddsReplyTopic(const std::string& fully_qualified) { return "rr" + fully_qualified + "Reply"; }

}  // namespace lanegeo::dds
