#include "polyline_ops.hpp"

#include <algorithm>
#include <cmath>

namespace lanegeo::sim::geom {
namespace {
std::size_t segmentIndex(const std::vector<double>& cum, double s) {
  const auto it = std::upper_bound(cum.begin(), cum.end(), s);
  const auto k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, it - cum.begin()));
  return std::min(k, cum.size() - 1) - 1;  // segment [k, k+1]
}
}  // namespace

std::vector<double> cumulativeLengths(const Polyline2& line) {
  std::vector<double> cum(line.size(), 0.0);
  for (std::size_t k = 1; k < line.size(); ++k) cum[k] = cum[k - 1] + (line[k] - line[k - 1]).norm();
  return cum;
}

double length(const Polyline2& line) {
  double total = 0.0;
  for (std::size_t k = 1; k < line.size(); ++k) total += (line[k] - line[k - 1]).norm();
  return total;
}

Vec2 pointAt(const Polyline2& line, const std::vector<double>& cum, double s) {
  if (line.size() == 1) return line.front();
  const std::size_t k = segmentIndex(cum, s);
  const double seg = cum[k + 1] - cum[k];
  const double t = seg > 0.0 ? std::clamp((s - cum[k]) / seg, 0.0, 1.0) : 0.0;
  return line[k] + t * (line[k + 1] - line[k]);
}

Vec2 tangentAt(const Polyline2& line, const std::vector<double>& cum, double s) {
  if (line.size() < 2) return {1.0, 0.0};
  std::size_t k = segmentIndex(cum, s);
  // Skip zero-length segments (repeated points) within a bounded search.
  for (std::size_t tries = 0; tries < line.size() && (line[k + 1] - line[k]).norm() < 1e-9; ++tries) {
    if (k + 2 < line.size()) ++k; else break;
  }
  const Vec2 d = line[k + 1] - line[k];
  const double n = d.norm();
  return n > 1e-12 ? Vec2(d / n) : Vec2(1.0, 0.0);
}

Polyline2 subLine(const Polyline2& line, const std::vector<double>& cum, double s0, double s1) {
  Polyline2 out;
  if (line.empty()) return out;
  const double total = cum.back();
  s0 = std::clamp(s0, 0.0, total);
  s1 = std::clamp(s1, s0, total);
  out.push_back(pointAt(line, cum, s0));
  for (std::size_t k = 0; k < line.size(); ++k) {
    if (cum[k] > s0 + 1e-9 && cum[k] < s1 - 1e-9) out.push_back(line[k]);
  }
  out.push_back(pointAt(line, cum, s1));
  return out;
}

Polyline2 offsetLine(const Polyline2& line, double offset_m) {
  Polyline2 out;
  const std::size_t n = line.size();
  if (n < 2) return line;
  out.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 d_in = k > 0 ? Vec2((line[k] - line[k - 1]).normalized()) : Vec2::Zero();
    const Vec2 d_out = k + 1 < n ? Vec2((line[k + 1] - line[k]).normalized()) : Vec2::Zero();
    Vec2 bis = d_in + d_out;
    if (bis.norm() < 1e-9) bis = k + 1 < n ? d_out : d_in;
    bis.normalize();
    // Miter: keep the offset distance to both adjacent segments (clamped at sharp corners).
    const Vec2 seg_dir = k + 1 < n ? d_out : d_in;
    const double cos_half = std::max(0.3, bis.dot(seg_dir));
    out.push_back(line[k] + leftNormal(bis) * (offset_m / cos_half));
  }
  return out;
}

Polyline2 reversedLine(const Polyline2& line) { return Polyline2(line.rbegin(), line.rend()); }

Polyline2 bezierConnector(const Vec2& p0, const Vec2& dir0, const Vec2& p1, const Vec2& dir1,
                          double step_m) {
  const double chord = (p1 - p0).norm();
  const double phi = std::abs(std::atan2(dir0.x() * dir1.y() - dir0.y() * dir1.x(), dir0.dot(dir1)));
  double arm = chord / 3.0;
  if (phi > 1e-3) {
    const double radius = chord / (2.0 * std::max(1e-6, std::sin(phi / 2.0)));
    arm = 4.0 / 3.0 * std::tan(phi / 4.0) * radius;
  }
  arm = std::clamp(arm, 0.25 * chord, 1.5 * chord + 2.0);
  const Vec2 c0 = p0 + arm * dir0;
  const Vec2 c1 = p1 - arm * dir1;
  const double approx_len = chord + arm * phi;
  const int steps = std::clamp(static_cast<int>(std::ceil(approx_len / step_m)), 2, 400);
  Polyline2 out;
  out.reserve(static_cast<std::size_t>(steps) + 1);
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps, u = 1.0 - t;
    out.push_back(u * u * u * p0 + 3.0 * u * u * t * c0 + 3.0 * u * t * t * c1 + t * t * t * p1);
  }
  return out;
}

Polyline2 filletedPath(const std::vector<Vec2>& corners, const std::vector<double>& radii,
                       double step_m) {
  Polyline2 out;
  if (corners.size() < 2) return Polyline2(corners.begin(), corners.end());
  out.push_back(corners.front());
  for (std::size_t k = 1; k + 1 < corners.size(); ++k) {
    const Vec2 a = (corners[k] - corners[k - 1]).normalized();
    const Vec2 b = (corners[k + 1] - corners[k]).normalized();
    const double turn = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));  // signed
    const double r = radii[std::min(k - 1, radii.size() - 1)];
    const double tangent_len = r * std::tan(std::abs(turn) / 2.0);
    const Vec2 start = corners[k] - a * tangent_len;
    out.push_back(start);
    // Arc centre to the inside of the turn.
    const double side = turn >= 0.0 ? 1.0 : -1.0;
    const Vec2 centre = start + side * r * leftNormal(a);
    const double a0 = angleOf(start - centre);
    const int steps = std::clamp(static_cast<int>(std::ceil(std::abs(turn) * r / step_m)), 1, 100000);
    for (int i = 1; i <= steps; ++i) {
      const double ang = a0 + turn * static_cast<double>(i) / steps;
      out.push_back(centre + r * unitFromAngle(ang));
    }
  }
  out.push_back(corners.back());
  return resample(out, step_m);
}

Polyline2 resample(const Polyline2& line, double step_m) {
  if (line.size() < 2 || !(step_m > 0.0)) return line;
  const std::vector<double> cum = cumulativeLengths(line);
  const double total = cum.back();
  const auto count = static_cast<std::size_t>(std::floor(total / step_m));
  Polyline2 out;
  out.reserve(count + 2);
  for (std::size_t i = 0; i <= count; ++i) out.push_back(pointAt(line, cum, static_cast<double>(i) * step_m));
  if (total - static_cast<double>(count) * step_m > 1e-6) out.push_back(line.back());
  return out;
}

}  // namespace lanegeo::sim::geom
