// Private helpers shared by the SVG writers: XML escaping and compact number formatting.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace lanegeo::eval::detail {

inline std::string xmlEscape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

/// `v` with `decimals` decimals ("0" for non-finite values, which SVG cannot hold).
inline std::string num(double v, int decimals = 2) {
  if (!std::isfinite(v)) return "0";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace lanegeo::eval::detail
