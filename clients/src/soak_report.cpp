#include "soak_report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <stdexcept>

#include "dds_percentiles.hpp"

namespace lanegeo::cli {

void SoakTotals::add(const ReplayResult& r) {
  frames_sent += r.frames_sent;
  poses += r.poses_received;
  dropped_by_service += r.dropped_by_service;
  timed_out += r.timed_out;
  write_failures += r.write_failures;
  for (const double ms : r.latency_ms) {
    if (first_window.size() < hour) first_window.push_back(ms);
    last_window.push_back(ms);
    if (last_window.size() > hour) last_window.pop_front();
    chunk.push_back(ms);
  }
}

SoakSample sampleNow(SoakTotals& totals, double rss_mb, std::chrono::steady_clock::time_point start) {
  SoakSample s;
  s.frames = totals.frames_sent;
  s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  s.rss_mb = rss_mb;
  const LatencySummary l = summarizeLatency(std::move(totals.chunk));
  totals.chunk.clear();
  s.p50_ms = l.p50_ms;
  s.p99_ms = l.p99_ms;
  return s;
}

SoakVerdict judgeSoak(const std::vector<SoakSample>& samples, const SoakTotals& totals) {
  SoakVerdict v;
  v.accounted = totals.frames_sent > 0 && totals.timed_out == 0 && totals.write_failures == 0 &&
                totals.poses + totals.dropped_by_service == totals.frames_sent;
  if (!samples.empty()) {
    const std::size_t warm = std::max<std::size_t>(1, samples.size() / 10) - 1;
    v.rss_warm_mb = samples[warm].rss_mb;
    v.rss_last_mb = samples.back().rss_mb;
    v.rss_growth = v.rss_warm_mb > 0.0 ? (v.rss_last_mb - v.rss_warm_mb) / v.rss_warm_mb : 0.0;
  }
  v.p99_first_ms = summarizeLatency(totals.first_window).p99_ms;
  v.p99_last_ms = summarizeLatency({totals.last_window.begin(), totals.last_window.end()}).p99_ms;
  v.p99_change = v.p99_first_ms > 0.0 ? (v.p99_last_ms - v.p99_first_ms) / v.p99_first_ms : 0.0;
  v.rss_flat = v.rss_warm_mb > 0.0 && v.rss_growth <= 0.05;
  v.no_creep = v.p99_first_ms > 0.0 && std::abs(v.p99_change) <= 0.10;
  return v;
}

void printSoakVerdict(std::ostream& out, const SoakVerdict& v, const SoakTotals& t) {
  out << std::fixed << std::setprecision(1) << "frames sent " << t.frames_sent << ", poses " << t.poses
      << ", dropped by the service " << t.dropped_by_service << ", timed out " << t.timed_out
      << ", write failures " << t.write_failures << ": every frame accounted for: "
      << (v.accounted ? "yes" : "NO") << "\n"
      << "RSS " << v.rss_warm_mb << " MB after warm-up -> " << v.rss_last_mb << " MB at the end ("
      << std::showpos << 100.0 * v.rss_growth << std::noshowpos << " %; target <= +5 %: "
      << (v.rss_flat ? "met" : "NOT met") << ")\n"
      << std::setprecision(2) << "p99 first " << t.hour << " frames " << v.p99_first_ms << " ms, last "
      << t.hour << " frames " << v.p99_last_ms << " ms (" << std::showpos << 100.0 * v.p99_change
      << std::noshowpos << " %; target within 10 %: " << (v.no_creep ? "met" : "NOT met") << ")\n";
}

void writeSoakCsv(const std::string& path, const std::vector<SoakSample>& samples) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write");
  out << "frames,wall_s,rss_mb,p50_ms,p99_ms\n" << std::fixed;
  for (const auto& s : samples) {
    out << s.frames << "," << std::setprecision(1) << s.wall_s << "," << std::setprecision(2) << s.rss_mb
        << "," << std::setprecision(3) << s.p50_ms << "," << s.p99_ms << "\n";
  }
}

namespace {

/// One panel: a polyline of (frames, value) in a box at `top`, with its min and max labelled.
void panel(std::ostream& out, const std::vector<SoakSample>& samples, double SoakSample::*value,
           const std::string& label, double top) {
  constexpr double kLeft = 70.0, kWidth = 620.0, kHeight = 150.0;
  double lo = 0.0, hi = 1e-9;
  for (const auto& s : samples) hi = std::max(hi, s.*value);
  const double last_frames = samples.empty() ? 1.0 : std::max<double>(1.0, static_cast<double>(samples.back().frames));
  out << "<rect x='" << kLeft << "' y='" << top << "' width='" << kWidth << "' height='" << kHeight
      << "' fill='none' stroke='#888'/>\n<text x='" << kLeft << "' y='" << top - 6 << "'>" << label << "</text>\n"
      << "<text x='" << kLeft - 6 << "' y='" << top + 12 << "' text-anchor='end'>" << hi << "</text>\n"
      << "<text x='" << kLeft - 6 << "' y='" << top + kHeight << "' text-anchor='end'>" << lo << "</text>\n"
      << "<polyline fill='none' stroke='#1f77b4' stroke-width='1.5' points='";
  for (const auto& s : samples) {
    out << kLeft + kWidth * static_cast<double>(s.frames) / last_frames << ","
        << top + kHeight * (1.0 - (s.*value - lo) / (hi - lo)) << " ";
  }
  out << "'/>\n";
}

}  // namespace

void writeSoakSvg(const std::string& path, const std::vector<SoakSample>& samples, const std::string& title) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write");
  out << std::fixed << std::setprecision(1)
      << "<svg xmlns='http://www.w3.org/2000/svg' width='720' height='440' font-family='sans-serif' "
         "font-size='12'>\n<text x='70' y='18' font-size='14'>lanegeo bench soak: "
      << title << ", " << (samples.empty() ? 0 : samples.back().frames) << " frames</text>\n";
  panel(out, samples, &SoakSample::rss_mb, "service RSS (MB)", 50.0);
  panel(out, samples, &SoakSample::p99_ms, "end-to-end p99 per sample (ms)", 250.0);
  out << "<text x='690' y='420' text-anchor='end'>frames sent</text>\n</svg>\n";
}

}  // namespace lanegeo::cli
