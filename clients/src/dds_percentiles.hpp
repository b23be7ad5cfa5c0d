// Order statistics of a latency sample, for the clients' summaries.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace lanegeo::cli {

struct LatencySummary {
  std::size_t count = 0;
  double p50_ms = 0.0;
  double p99_ms = 0.0;
  double max_ms = 0.0;
};

/// The nearest-rank p-th percentile of sorted, non-empty `ms`: the ceil(p/100 * n)-th smallest.
inline double nearestRank(const std::vector<double>& ms, double p) {
  const auto r = static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(ms.size())));
  return ms[std::min(ms.size(), std::max<std::size_t>(r, 1)) - 1];
}

/// Nearest-rank percentiles; zeros when empty.
inline LatencySummary summarizeLatency(std::vector<double> ms) {
  LatencySummary s;
  s.count = ms.size();
  if (ms.empty()) return s;
  std::sort(ms.begin(), ms.end());
  s.p50_ms = nearestRank(ms, 50.0);
  s.p99_ms = nearestRank(ms, 99.0);
  s.max_ms = ms.back();
  return s;
}

}  // namespace lanegeo::cli
