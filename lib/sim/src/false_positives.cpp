#include "false_positives.hpp"

#include <algorithm>
#include <cmath>

#include "polyline_ops.hpp"

namespace lanegeo::sim {
namespace {
using geom::Vec2;
constexpr double kPi = 3.14159265358979323846;
constexpr double kAlongRoadHeadingSigmaRad = 0.3;  // most free false lines run roughly along the road
constexpr double kAlongRoadFraction = 0.7;
constexpr double kMaxCurvaturePerM = 0.02;

bool inside(const Vec2& p, const DetectionNoiseConfig& c) {
  return p.x() >= c.min_x_m && p.x() <= c.max_x_m && std::abs(p.y()) <= c.max_abs_y_m;
}

// The longest run of consecutive points inside the visible area.
core::Polyline2 longestInsideRun(const core::Polyline2& line, const DetectionNoiseConfig& c) {
  core::Polyline2 best, run;
  for (const Vec2& p : line) {
    if (inside(p, c)) {
      run.push_back(p);
      if (run.size() > best.size()) best = run;
    } else {
      run.clear();
    }
  }
  return best;
}

core::Polyline2 shiftedCopy(const core::Polyline2& real, const DetectionNoiseConfig& c, Rng& rng) {
  const double side = rng.bernoulli(0.5) ? 1.0 : -1.0;
  core::Polyline2 line = geom::offsetLine(real, side * rng.uniform(c.parallel_offset_min_m, c.parallel_offset_max_m));
  if (line.size() > 3 && rng.bernoulli(0.5)) {  // often only part of it
    const std::size_t keep = 2 + rng.index(line.size() - 2);
    const std::size_t first = rng.index(line.size() - keep + 1);
    line = core::Polyline2(line.begin() + static_cast<std::ptrdiff_t>(first),
                           line.begin() + static_cast<std::ptrdiff_t>(first + keep));
  }
  return line;
}

core::Polyline2 freeLine(const DetectionNoiseConfig& c, Rng& rng) {
  Vec2 p = rng.uniform2(c.min_x_m, c.max_x_m, -c.max_abs_y_m, c.max_abs_y_m);
  double heading = rng.bernoulli(kAlongRoadFraction) ? rng.normal(kAlongRoadHeadingSigmaRad)
                                                     : rng.uniform(-kPi, kPi);
  const double curvature = rng.uniform(-kMaxCurvaturePerM, kMaxCurvaturePerM);
  const double len = rng.uniform(c.false_positive_min_length_m, c.false_positive_max_length_m);
  const auto n = static_cast<int>(std::max(1.0, std::round(len / c.point_spacing_m)));
  const double step = len / n;
  core::Polyline2 line{p};
  for (int i = 0; i < n; ++i) {
    p += step * geom::unitFromAngle(heading);
    heading += curvature * step;
    line.push_back(p);
  }
  return line;
}
}  // namespace

void appendFalsePositives(const std::vector<core::Polyline2>& real, const DetectionNoiseConfig& config,
                          Rng& rng, std::vector<core::DetectedMarking>& out) {
  const int count = rng.integer(config.false_positives_min_per_frame, config.false_positives_max_per_frame);
  for (int f = 0; f < count; ++f) {
    const bool parallel = !real.empty() && rng.bernoulli(config.false_positive_parallel_fraction);
    core::Polyline2 line;
    for (int attempt = 0; attempt < 8 && line.size() < 2; ++attempt) {  // redraw lines that leave the area
      line = parallel ? shiftedCopy(real[rng.index(real.size())], config, rng) : freeLine(config, rng);
      for (auto& p : line) p += rng.normal2(config.point_noise_sigma_m);
      line = longestInsideRun(line, config);
    }
    if (line.size() < 2) continue;
    core::DetectedMarking d;
    d.type = rng.bernoulli(0.5) ? core::MarkingType::Solid : core::MarkingType::Dashed;
    d.confidence = static_cast<float>(rng.uniform(config.confidence_min, 1.0));
    d.points = std::move(line);
    out.push_back(std::move(d));
  }
}

}  // namespace lanegeo::sim
