// Minimal readers of our IDL files and of ROS 2 .msg/.srv files, enough to compare the
// fields (type and name, in order) and the constants they declare.
#pragma once

#include <algorithm>
#include <cctype>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace lanegeo::test {

struct Decl {
  std::string type;  // IDL spelling, e.g. "sequence<geometry_msgs::msg::Point>", "double[36]"
  std::string name;  // field name, or "NAME=VALUE" for a constant
  bool operator==(const Decl& o) const { return type == o.type && name == o.name; }
};

inline std::string readFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Fields of `struct <name> { ... };` in an IDL text, arrays written as "type[N]".
inline std::vector<Decl> idlFields(const std::string& idl, const std::string& name) {
  const std::regex block("struct " + name + " \\{([^}]*)\\};");
  std::smatch m;
  if (!std::regex_search(idl, m, block)) throw std::runtime_error("no struct " + name);
  std::vector<Decl> out;
  const std::regex field("\\s*(\\S+)\\s+(\\w+)(\\[(\\d+)\\])?;");
  const std::string body = m[1];
  for (std::sregex_iterator it(body.begin(), body.end(), field), end; it != end; ++it) {
    std::string type = (*it)[1];
    if ((*it)[3].matched) type += "[" + (*it)[4].str() + "]";
    out.push_back({type, (*it)[2]});
  }
  return out;
}

/// Constants of `module <name>_Constants { const T N = V; ... };`.
inline std::vector<Decl> idlConstants(const std::string& idl, const std::string& name) {
  std::vector<Decl> out;
  const std::regex block("module " + name + "_Constants \\{([^}]*)\\};");
  std::smatch m;
  if (!std::regex_search(idl, m, block)) return out;
  const std::regex c("const\\s+(\\w+)\\s+(\\w+)\\s*=\\s*(\\d+);");
  const std::string body = m[1];
  for (std::sregex_iterator it(body.begin(), body.end(), c), end; it != end; ++it) {
    out.push_back({(*it)[1], (*it)[2].str() + "=" + (*it)[3].str()});
  }
  return out;
}

/// A ROS 2 interface type in IDL spelling; `pkg` resolves same-package names.
inline std::string rosTypeToIdl(std::string t, const std::string& pkg) {
  std::string suffix;
  bool sequence = false;
  if (const auto b = t.find('['); b != std::string::npos) {
    const std::string dims = t.substr(b);
    t = t.substr(0, b);
    if (dims == "[]") sequence = true; else suffix = dims;
  }
  static const std::vector<std::pair<std::string, std::string>> prim = {
      {"float64", "double"}, {"float32", "float"}, {"byte", "octet"}, {"bool", "boolean"}};
  std::string idl = t;
  for (const auto& [ros, i] : prim) if (t == ros) idl = i;
  if (t.find('/') != std::string::npos) {
    idl = t.substr(0, t.find('/')) + "::msg::" + t.substr(t.find('/') + 1);
  } else if (!t.empty() && std::isupper(static_cast<unsigned char>(t[0]))) {
    idl = pkg + "::msg::" + t;
  }
  return sequence ? "sequence<" + idl + ">" : idl + suffix;
}

/// Fields and constants of one section of a .msg / .srv text.
inline void rosDecls(const std::string& text, const std::string& pkg, std::vector<Decl>& fields,
                     std::vector<Decl>& constants) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    line = line.substr(0, line.find('#'));
    std::istringstream ls(line);
    std::string type, rest;
    if (!(ls >> type)) continue;
    std::getline(ls, rest);
    rest.erase(std::remove_if(rest.begin(), rest.end(), ::isspace), rest.end());
    if (const auto eq = rest.find('='); eq != std::string::npos) {
      constants.push_back({rosTypeToIdl(type, pkg), rest});
    } else {
      fields.push_back({rosTypeToIdl(type, pkg), rest});
    }
  }
}

}  // namespace lanegeo::test
