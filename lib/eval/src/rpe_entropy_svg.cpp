#include "lanegeo/eval/rpe_entropy_svg.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "svg_text.hpp"

namespace lanegeo::eval {
namespace {

using detail::num;
using detail::xmlEscape;

constexpr double kLeftPx = 70.0, kRightPx = 20.0, kTopPx = 40.0, kGapPx = 50.0;
constexpr int kTicks = 5;

/// Linear map of [lo, hi] onto pixel rows [bottom, top].
struct Axis {
  double lo, hi, bottom_px, top_px;
  double px(double v) const {
    const double span = (hi > lo) ? hi - lo : 1.0;
    return bottom_px - (v - lo) / span * (bottom_px - top_px);
  }
};

void appendPanel(std::ostringstream& os, const Axis& y, double x0, double x1,
                 const std::string& label) {
  os << "<rect x=\"" << num(x0) << "\" y=\"" << num(y.top_px) << "\" width=\""
     << num(x1 - x0) << "\" height=\"" << num(y.bottom_px - y.top_px)
     << "\" fill=\"none\" stroke=\"black\"/>\n";
  for (int k = 0; k <= kTicks; ++k) {
    const double v = y.lo + (y.hi - y.lo) * k / kTicks;
    os << "<text x=\"" << num(x0 - 5) << "\" y=\"" << num(y.px(v) + 4)
       << "\" text-anchor=\"end\">" << num(v, 3) << "</text>\n";
  }
  os << "<text x=\"15\" y=\"" << num((y.top_px + y.bottom_px) / 2) << "\" transform=\"rotate(-90 15 "
     << num((y.top_px + y.bottom_px) / 2) << ")\" text-anchor=\"middle\">" << xmlEscape(label)
     << "</text>\n";
}

void appendLine(std::ostringstream& os, const std::vector<double>& t, const std::vector<double>& v,
                double t0, double t_span, double x0, double x1, const Axis& y,
                const std::string& colour) {
  std::ostringstream pts;
  std::size_t count = 0;
  const auto flush = [&] {
    if (count >= 2)
      os << "<polyline fill=\"none\" stroke-width=\"1\" stroke=\"" << xmlEscape(colour)
         << "\" points=\"" << pts.str() << "\"/>\n";
    pts.str("");
    count = 0;
  };
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(v[i])) {
      flush();
      continue;
    }
    const double x = x0 + (t[i] - t0) / t_span * (x1 - x0);
    pts << num(x, 1) << ',' << num(y.px(std::clamp(v[i], y.lo, y.hi)), 1) << ' ';
    ++count;
  }
  flush();
}

}  // namespace

double pearsonCorrelation(const std::vector<double>& a, const std::vector<double>& b) {
  const std::size_t n = std::min(a.size(), b.size());
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0, m = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(a[i]) || !std::isfinite(b[i])) continue;
    sa += a[i];
    sb += b[i];
    saa += a[i] * a[i];
    sbb += b[i] * b[i];
    sab += a[i] * b[i];
    m += 1;
  }
  if (m < 2) return std::nan("");
  const double cov = sab - sa * sb / m;
  const double va = saa - sa * sa / m, vb = sbb - sb * sb / m;
  if (!(va > 0) || !(vb > 0)) return std::nan("");
  return cov / std::sqrt(va * vb);
}

std::string renderRpeEntropySvg(const RpeEntropyPlot& plot, const RpeEntropySvgConfig& cfg) {
  const std::size_t n = plot.stamps_s.size();
  if (n == 0) throw std::invalid_argument("renderRpeEntropySvg: no frames");
  if (plot.pseudo_entropy.size() != n)
    throw std::invalid_argument("renderRpeEntropySvg: pseudo_entropy length differs from stamps");
  for (const auto& s : plot.series)
    if (s.rpe_translation_m.size() != n)
      throw std::invalid_argument("renderRpeEntropySvg: series '" + s.label +
                                  "' length differs from stamps");

  // 1. Ranges: time on x; RPE [0, max]; S [min, 0].
  const double t0 = plot.stamps_s.front();
  const double t_span = std::max(plot.stamps_s.back() - t0, 1e-9);
  double rpe_max = 0.0, s_min = 0.0;
  for (const auto& s : plot.series)
    for (const double v : s.rpe_translation_m)
      if (std::isfinite(v)) rpe_max = std::max(rpe_max, v);
  for (const double v : plot.pseudo_entropy)
    if (std::isfinite(v)) s_min = std::min(s_min, v);
  if (!(rpe_max > 0)) rpe_max = 1.0;
  if (!(s_min < 0)) s_min = -1.0;

  const double x0 = kLeftPx, x1 = cfg.width_px - kRightPx;
  const Axis rpe_axis{0.0, rpe_max, kTopPx + cfg.panel_height_px, kTopPx};
  const double s_top = kTopPx + cfg.panel_height_px + kGapPx;
  const Axis s_axis{s_min, 0.0, s_top + cfg.panel_height_px, s_top};
  const double height_px = s_top + cfg.panel_height_px + 45.0;

  std::ostringstream os;
  os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
     << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(cfg.width_px, 0)
     << "\" height=\"" << num(height_px, 0) << "\" viewBox=\"0 0 " << num(cfg.width_px, 0)
     << ' ' << num(height_px, 0) << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
     << "<title>" << xmlEscape(plot.title) << "</title>\n"
     << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
     << "<text x=\"" << num(x0) << "\" y=\"20\" font-size=\"14\">" << xmlEscape(plot.title)
     << "</text>\n";

  // 2. Panels with value ticks, then the time ticks under the lower panel.
  appendPanel(os, rpe_axis, x0, x1, "RPE translation (m)");
  appendPanel(os, s_axis, x0, x1, "pseudo-entropy S (Eq. 7)");
  for (int k = 0; k <= kTicks; ++k) {
    const double x = x0 + (x1 - x0) * k / kTicks;
    os << "<text x=\"" << num(x) << "\" y=\"" << num(s_axis.bottom_px + 16)
       << "\" text-anchor=\"middle\">" << num(t_span * k / kTicks, 0) << "</text>\n";
  }
  os << "<text x=\"" << num((x0 + x1) / 2) << "\" y=\"" << num(s_axis.bottom_px + 34)
     << "\" text-anchor=\"middle\">time since start (s)</text>\n";

  // 3. Curves and legend (with the correlation of RPE and −S, the paper's claim).
  std::vector<double> neg_s(n);
  for (std::size_t i = 0; i < n; ++i) neg_s[i] = -plot.pseudo_entropy[i];
  appendLine(os, plot.stamps_s, plot.pseudo_entropy, t0, t_span, x0, x1, s_axis, "#2ca02c");
  double legend_y = kTopPx + 16;
  for (const auto& s : plot.series) {
    appendLine(os, plot.stamps_s, s.rpe_translation_m, t0, t_span, x0, x1, rpe_axis, s.colour);
    const double r = pearsonCorrelation(s.rpe_translation_m, neg_s);
    os << "<text x=\"" << num(x1 - 8) << "\" y=\"" << num(legend_y)
       << "\" text-anchor=\"end\" fill=\"" << xmlEscape(s.colour) << "\">" << xmlEscape(s.label)
       << " (corr. with -S: " << (std::isfinite(r) ? num(r, 2) : std::string("n/a"))
       << ")</text>\n";
    legend_y += 16;
  }
  os << "</svg>\n";
  return os.str();
}

}  // namespace lanegeo::eval
