#include "lanegeo/service/service_stats.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace lanegeo::service {

namespace {
// At most this many latency samples are kept (a minute at 1 kHz).
constexpr std::size_t kMaxLatencySamples = 60000;
constexpr std::chrono::seconds kKeep{60};
}  // namespace

const char* toString(DropReason reason) {
  switch (reason) {
    case DropReason::QueueOverflow: return "queue_overflow";
    case DropReason::NoOdometry: return "no_odometry";
    case DropReason::OdometryNotCovered: return "odometry_not_covered";
    case DropReason::OdometryTooOld: return "odometry_too_old";
    case DropReason::OdometryGap: return "odometry_gap";
    case DropReason::InvalidStamp: return "invalid_stamp";
    case DropReason::OutOfOrder: return "out_of_order";
    case DropReason::InvalidPrior: return "invalid_prior";
    case DropReason::InternalError: return "internal_error";
    case DropReason::kCount: break;
  }
  return "unknown";
}

std::uint64_t ServiceStats::droppedTotal() const {
  std::uint64_t total = 0;
  for (const auto& d : dropped_) total += d;
  return total;
}

void TimedSamples::record(double ms) {
  const auto now = std::chrono::steady_clock::now();
  std::lock_guard<std::mutex> lock(mutex_);
  samples_.emplace_back(now, ms);
  while (samples_.size() > kMaxLatencySamples || (!samples_.empty() && now - samples_.front().first > kKeep)) {
    samples_.pop_front();
  }
}

void TimedSamples::appendBetween(std::chrono::steady_clock::time_point since,
                                 std::chrono::steady_clock::time_point until, std::vector<double>& out) const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [t, ms] : samples_) {
    if (t >= since && t < until) out.push_back(ms);
  }
}

LatencySummary summarizeLatency(std::vector<double> values) {
  LatencySummary s;
  s.samples = values.size();
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  auto at = [&values](double q) {  // nearest-rank percentile
    const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
    return values[std::min(values.size() - 1, rank == 0 ? 0 : rank - 1)];
  };
  s.p50_ms = at(0.50);
  s.p99_ms = at(0.99);
  s.max_ms = values.back();
  return s;
}

void ServiceStats::recordLatency(double ms) { latencies_.record(ms); }

LatencySummary ServiceStats::latency(std::chrono::seconds window) const {
  std::vector<double> values;
  const auto now = std::chrono::steady_clock::now();
  latencies_.appendBetween(now - window, now + std::chrono::seconds(1), values);
  return summarizeLatency(std::move(values));
}

}  // namespace lanegeo::service
