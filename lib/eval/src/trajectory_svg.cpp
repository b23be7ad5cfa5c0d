#include "lanegeo/eval/trajectory_svg.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "svg_text.hpp"

namespace lanegeo::eval {
namespace {

using detail::num;
using detail::xmlEscape;

struct Box {
  double min_x = std::numeric_limits<double>::infinity();
  double min_y = std::numeric_limits<double>::infinity();
  double max_x = -std::numeric_limits<double>::infinity();
  double max_y = -std::numeric_limits<double>::infinity();
  void add(double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    min_x = std::min(min_x, x);
    min_y = std::min(min_y, y);
    max_x = std::max(max_x, x);
    max_y = std::max(max_y, y);
  }
  bool empty() const { return !(min_x <= max_x && min_y <= max_y); }
  bool contains(double x, double y) const {
    return x >= min_x && x <= max_x && y >= min_y && y <= max_y;
  }
};

std::string elementId(const std::string& label) {
  std::string id = "traj-";
  for (const char c : label) id += std::isalnum(static_cast<unsigned char>(c)) ? c : '-';
  return id;
}

/// "x,-y x,-y ..." for a polyline; SVG y points down, world y (north) up.
void appendPoints(std::ostringstream& os, double x, double y) {
  os << num(x) << ',' << num(-y) << ' ';
}

const char* markingColour(core::MarkingType t) {
  switch (t) {
    case core::MarkingType::Solid: return "#555555";
    case core::MarkingType::Dashed: return "#8c8c8c";
    case core::MarkingType::Unknown: break;
  }
  return "#b0b0b0";
}

}  // namespace

std::string renderTrajectorySvg(const TrajectoryPlot& plot, const TrajectorySvgConfig& cfg) {
  // 1. Extent: the trajectories (the map may be far larger than the drive); the map only
  //    when there is no trajectory.
  Box box;
  for (const auto& t : plot.trajectories)
    for (const auto& p : t.poses) box.add(p.pose.x, p.pose.y);
  if (box.empty())
    for (const auto& m : plot.markings)
      for (const auto& p : m.points) box.add(p.x(), p.y());
  if (box.empty()) throw std::invalid_argument("renderTrajectorySvg: nothing to draw");
  box.min_x -= cfg.margin_m;
  box.min_y -= cfg.margin_m;
  box.max_x += cfg.margin_m;
  box.max_y += cfg.margin_m;
  // Keep the picture at least min_aspect high (or wide), centred, so a long straight
  // drive still leaves room for the legend.
  const double grow_y = cfg.min_aspect * (box.max_x - box.min_x) - (box.max_y - box.min_y);
  if (grow_y > 0) {
    box.min_y -= grow_y / 2;
    box.max_y += grow_y / 2;
  }
  const double grow_x = cfg.min_aspect * (box.max_y - box.min_y) - (box.max_x - box.min_x);
  if (grow_x > 0) {
    box.min_x -= grow_x / 2;
    box.max_x += grow_x / 2;
  }
  const double width_m = box.max_x - box.min_x;
  const double height_m = box.max_y - box.min_y;
  const double height_px = cfg.image_width_px * height_m / width_m;
  const double font_m = std::max(width_m, height_m) / 60.0;

  std::ostringstream os;
  os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
     << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(cfg.image_width_px, 0)
     << "\" height=\"" << num(height_px, 0) << "\" viewBox=\"" << num(box.min_x) << ' '
     << num(-box.max_y) << ' ' << num(width_m) << ' ' << num(height_m) << "\">\n"
     << "<!-- world frame in metres: x east = SVG x, y north = -SVG y -->\n"
     << "<title>" << xmlEscape(plot.title) << "</title>\n"
     << "<rect x=\"" << num(box.min_x) << "\" y=\"" << num(-box.max_y) << "\" width=\""
     << num(width_m) << "\" height=\"" << num(height_m) << "\" fill=\"white\"/>\n";

  // 2. Map markings that reach into the extent.
  os << "<g id=\"map\" fill=\"none\" stroke-width=\"0.8\">\n";
  for (const auto& m : plot.markings) {
    const bool inside = std::any_of(m.points.begin(), m.points.end(), [&](const auto& p) {
      return box.contains(p.x(), p.y());
    });
    if (!inside || m.points.size() < 2) continue;
    std::ostringstream pts;
    for (const auto& p : m.points) appendPoints(pts, p.x(), p.y());
    os << "<polyline vector-effect=\"non-scaling-stroke\" stroke=\"" << markingColour(m.type)
       << "\" points=\"" << pts.str() << "\"/>\n";
  }
  os << "</g>\n";

  // 3. Trajectories, broken at time gaps.
  for (const auto& t : plot.trajectories) {
    os << "<g id=\"" << elementId(t.label) << "\" fill=\"none\" stroke=\""
       << xmlEscape(t.colour) << "\" stroke-width=\"" << num(t.stroke_px, 1) << "\">\n";
    std::ostringstream pts;
    std::size_t count = 0;
    const auto flush = [&] {
      if (count >= 2)
        os << "<polyline vector-effect=\"non-scaling-stroke\" points=\"" << pts.str()
           << "\"/>\n";
      pts.str("");
      count = 0;
    };
    for (std::size_t i = 0; i < t.poses.size(); ++i) {
      const auto& p = t.poses[i];
      if (!p.pose.isFinite()) continue;
      if (i > 0 && p.stamp - t.poses[i - 1].stamp > cfg.max_gap_s) flush();
      appendPoints(pts, p.pose.x, p.pose.y);
      ++count;
    }
    flush();
    os << "</g>\n";
  }

  // 4. Legend and a scale bar (top-left corner).
  os << "<g id=\"legend\" font-family=\"sans-serif\" font-size=\"" << num(font_m) << "\">\n";
  double y = -box.max_y + 1.5 * font_m;
  const double x = box.min_x + font_m;
  os << "<text x=\"" << num(x) << "\" y=\"" << num(y) << "\">" << xmlEscape(plot.title)
     << "</text>\n";
  for (const auto& t : plot.trajectories) {
    y += 1.3 * font_m;
    os << "<line x1=\"" << num(x) << "\" y1=\"" << num(y - 0.35 * font_m) << "\" x2=\""
       << num(x + 2 * font_m) << "\" y2=\"" << num(y - 0.35 * font_m) << "\" stroke=\""
       << xmlEscape(t.colour) << "\" stroke-width=\"" << num(0.3 * font_m) << "\"/>\n"
       << "<text x=\"" << num(x + 2.5 * font_m) << "\" y=\"" << num(y) << "\">"
       << xmlEscape(t.label) << "</text>\n";
  }
  const double bar_m = std::pow(10.0, std::floor(std::log10(width_m / 5.0)));
  y += 1.6 * font_m;
  os << "<line x1=\"" << num(x) << "\" y1=\"" << num(y) << "\" x2=\"" << num(x + bar_m)
     << "\" y2=\"" << num(y) << "\" stroke=\"black\" stroke-width=\"" << num(0.2 * font_m)
     << "\"/>\n<text x=\"" << num(x + bar_m + 0.5 * font_m) << "\" y=\"" << num(y + 0.35 * font_m)
     << "\">" << num(bar_m, 0) << " m</text>\n</g>\n</svg>\n";
  return os.str();
}

}  // namespace lanegeo::eval
