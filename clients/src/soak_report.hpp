// What `lanegeo bench soak` accumulates and concludes: totals of the replays, the samples
// taken every --sample-frames frames, the verdict against issue 12's soak targets (RSS
// growth <= 5 % after warm-up, p99 of the last hour within 10 % of the first, every frame
// accounted for), and the CSV / SVG outputs.
#pragma once

#include <chrono>
#include <cstddef>
#include <deque>
#include <iosfwd>
#include <string>
#include <vector>

#include "dds_replayer.hpp"

namespace lanegeo::cli {

struct SoakTotals {
  /// `hour_frames`: the length of the first / last windows compared (frames).
  explicit SoakTotals(std::size_t hour_frames) : hour(hour_frames) {}
  void add(const ReplayResult& r);

  std::size_t hour;
  std::size_t frames_sent = 0, poses = 0, dropped_by_service = 0, timed_out = 0, write_failures = 0;
  std::vector<double> first_window;  // latencies (ms) of the first `hour` frames with a pose
  std::deque<double> last_window;    // and of the last `hour`
  std::vector<double> chunk;         // since the last sample
};

struct SoakSample {
  std::size_t frames = 0;
  double wall_s = 0.0;
  double rss_mb = 0.0;
  double p50_ms = 0.0, p99_ms = 0.0;  // of the frames since the previous sample
};

/// A sample of now (clears totals.chunk).
SoakSample sampleNow(SoakTotals& totals, double rss_mb, std::chrono::steady_clock::time_point start);

struct SoakVerdict {
  double rss_warm_mb = 0.0;   // RSS at the end of warm-up (the first 10 % of the samples)
  double rss_last_mb = 0.0;
  double rss_growth = 0.0;    // (last - warm) / warm
  double p99_first_ms = 0.0, p99_last_ms = 0.0;
  double p99_change = 0.0;    // (last - first) / first
  bool accounted = false;     // every frame sent got its pose or a drop status
  bool rss_flat = false;      // growth <= 5 %
  bool no_creep = false;      // |change| <= 10 %
};

SoakVerdict judgeSoak(const std::vector<SoakSample>& samples, const SoakTotals& totals);
void printSoakVerdict(std::ostream& out, const SoakVerdict& v, const SoakTotals& totals);
void writeSoakCsv(const std::string& path, const std::vector<SoakSample>& samples);
/// Two panels over the frames sent: the service's RSS (MB) and the p99 latency (ms).
void writeSoakSvg(const std::string& path, const std::vector<SoakSample>& samples, const std::string& title);

}  // namespace lanegeo::cli
