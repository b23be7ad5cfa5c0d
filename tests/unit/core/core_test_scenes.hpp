// Small synthetic scenes for the core unit tests: maps built by hand and detections cut out
// of them at a known pose (vehicle frame), with deterministic noise and outliers.
#pragma once

#include <cmath>
#include <vector>

#include "lanegeo/core/marking.hpp"
#include "lanegeo/core/random.hpp"
#include "lanegeo/core/se2.hpp"

namespace lanegeo::core::test {

inline constexpr double kPi = 3.14159265358979323846;

inline Polyline2 line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double step) {
  Polyline2 out;
  const int n = static_cast<int>(std::ceil((b - a).norm() / step));
  for (int k = 0; k <= n; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / n));
  return out;
}

/// Quarter arc of radius r around c from angle a0 to a1 (rad), vertex every `step` metres.
inline Polyline2 arc(const Eigen::Vector2d& c, double r, double a0, double a1, double step) {
  Polyline2 out;
  const int n = std::max(2, static_cast<int>(std::ceil(std::abs(a1 - a0) * r / step)));
  for (int k = 0; k <= n; ++k) {
    const double a = a0 + (a1 - a0) * k / n;
    out.emplace_back(c.x() + r * std::cos(a), c.y() + r * std::sin(a));
  }
  return out;
}

/// A straight two-lane road along x (y = ±1.75 m, solid), from x0 to x1.
inline std::vector<MapMarking> straightRoad(double x0, double x1) {
  return {{1, MarkingType::Solid, line({x0, -1.75}, {x1, -1.75}, 5.0)},
          {2, MarkingType::Solid, line({x0, 1.75}, {x1, 1.75}, 5.0)}};
}

/// A 4-way intersection at the origin: two roads (x and y axes), edge lines at ±5 m that
/// stop at the corners, rounded by 6 m kerb arcs, dashed centre lines, and stop lines.
inline std::vector<MapMarking> intersection() {
  std::vector<MapMarking> m;
  std::uint64_t id = 100;
  const double e = 5.0, r = 6.0, len = 60.0, s = e + r;
  for (int sx : {-1, 1}) {
    for (int sy : {-1, 1}) {
      // Edge line of the x road in quadrant (sx, sy), the arc, the edge line of the y road.
      Polyline2 p = line({sx * len, sy * e}, {sx * s, sy * e}, 2.0);
      const Eigen::Vector2d c(sx * s, sy * s);
      const double a0 = std::atan2(-sy, 0.0), a1 = std::atan2(0.0, -sx);
      Polyline2 a = arc(c, r, a0, a0 + std::remainder(a1 - a0, 2 * kPi), 1.0);
      if ((a.front() - p.back()).norm() > (a.back() - p.back()).norm()) std::reverse(a.begin(), a.end());
      p.insert(p.end(), a.begin() + 1, a.end());
      Polyline2 q = line({sx * e, sy * s}, {sx * e, sy * len}, 2.0);
      p.insert(p.end(), q.begin() + 1, q.end());
      m.push_back({id++, MarkingType::Solid, p});
    }
    m.push_back({id++, MarkingType::Dashed, line({sx * s, 0.0}, {sx * len, 0.0}, 2.0)});
    m.push_back({id++, MarkingType::Dashed, line({0.0, sx * s}, {0.0, sx * len}, 2.0)});
  }
  m.push_back({id++, MarkingType::Solid, line({-s, 0.0}, {-s, -e}, 0.5)});  // stop lines
  m.push_back({id++, MarkingType::Solid, line({s, 0.0}, {s, e}, 0.5)});
  return m;
}

/// The parts of the map markings within the detector's area at `pose`, in the vehicle
/// frame, sampled every ~1 m, with Gaussian noise sigma (each coordinate).
inline std::vector<DetectedMarking> detect(const std::vector<MapMarking>& map, const Pose2& pose,
                                           double noise_sigma, Xoshiro256ss& rng,
                                           double max_x = 30.0, double max_abs_y = 12.0) {
  std::vector<DetectedMarking> out;
  const Pose2 inv = pose.inverse();
  for (const MapMarking& mk : map) {
    DetectedMarking d;
    d.type = mk.type;
    for (std::size_t i = 0; i + 1 < mk.points.size(); ++i) {
      const Eigen::Vector2d a = mk.points[i], b = mk.points[i + 1];
      const int n = std::max(1, static_cast<int>(std::round((b - a).norm())));
      for (int k = 0; k < n; ++k) {
        const Eigen::Vector2d v = inv.transform(a + (b - a) * (static_cast<double>(k) / n));
        const bool inside = v.x() >= 3.0 && v.x() <= max_x && std::abs(v.y()) <= max_abs_y;
        if (inside) {
          const double nx = noise_sigma * standardNormal(rng);  // x drawn first, then y
          d.points.push_back(v + Eigen::Vector2d(nx, noise_sigma * standardNormal(rng)));
        } else if (d.points.size() >= 2) {
          out.push_back(d);
          d.points.clear();
        } else {
          d.points.clear();
        }
      }
    }
    if (d.points.size() >= 2) out.push_back(d);
  }
  return out;
}

/// Adds `count` outlier polylines (random straight pieces, unknown type) in the area.
inline void addOutliers(std::vector<DetectedMarking>& det, int count, Xoshiro256ss& rng) {
  for (int k = 0; k < count; ++k) {
    const double ax = uniformReal(rng, 3.0, 30.0);
    const Eigen::Vector2d a(ax, uniformReal(rng, -12.0, 12.0));
    const double angle = uniformReal(rng, -kPi, kPi);
    const Eigen::Vector2d dir(std::cos(angle), std::sin(angle));
    DetectedMarking d;
    for (int i = 0; i < 8; ++i) d.points.push_back(a + dir * i);
    det.push_back(d);
  }
}

}  // namespace lanegeo::core::test
