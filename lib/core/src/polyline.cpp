#include "lanegeo/core/polyline.hpp"

#include <algorithm>
#include <cmath>

namespace lanegeo::core {

CleanedPolyline cleanPolyline(const Polyline2& in, double min_segment_m) {
  CleanedPolyline out;
  out.points.reserve(in.size());
  const CleanedPolyline dropped = cleanPolylineInto(in, min_segment_m, out.points);
  out.dropped_non_finite = dropped.dropped_non_finite;
  out.dropped_duplicates = dropped.dropped_duplicates;
  return out;
}

CleanedPolyline cleanPolylineInto(const Polyline2& in, double min_segment_m, Polyline2& out) {
  CleanedPolyline dropped;
  out.clear();
  for (const Eigen::Vector2d& p : in) {
    if (!p.allFinite()) {
      ++dropped.dropped_non_finite;
      continue;
    }
    if (!out.empty() && (p - out.back()).norm() < min_segment_m) {
      ++dropped.dropped_duplicates;
      continue;
    }
    out.push_back(p);
  }
  return dropped;
}

double polylineLength(const Polyline2& points) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

Polyline2 resamplePolyline(const Polyline2& points, double step_m, std::size_t max_points) {
  Polyline2 out;
  resamplePolylineInto(points, step_m, max_points, out);
  return out;
}

void resamplePolylineInto(const Polyline2& points, double step_m, std::size_t max_points, Polyline2& out) {
  out.clear();
  if (points.empty() || max_points == 0 || !(step_m > 0.0)) return;
  out.push_back(points.front());
  if (points.size() == 1) return;
  double next_s = step_m;  // arc length of the next sample
  double seg_start_s = 0.0;
  for (std::size_t i = 1; i < points.size() && out.size() < max_points; ++i) {
    const Eigen::Vector2d a = points[i - 1];
    const Eigen::Vector2d b = points[i];
    const double seg_len = (b - a).norm();
    // Bounded: at most seg_len / step + 1 samples per segment, and max_points overall.
    while (next_s <= seg_start_s + seg_len && out.size() < max_points) {
      const double u = seg_len > 0.0 ? (next_s - seg_start_s) / seg_len : 0.0;
      out.push_back(a + u * (b - a));
      next_s += step_m;
    }
    seg_start_s += seg_len;
  }
  const double remainder = seg_start_s - (next_s - step_m);
  if (out.size() < max_points && remainder > 0.5 * step_m) out.push_back(points.back());
}

namespace {
void signedDeltaAnglesInto(const Polyline2& points, std::vector<double>& out) {
  out.assign(points.size(), 0.0);
  for (std::size_t l = 1; l + 1 < points.size(); ++l) {
    const Eigen::Vector2d in = points[l] - points[l - 1];
    const Eigen::Vector2d outgoing = points[l + 1] - points[l];
    // atan2 of cross and dot: signed angle from `in` to `outgoing`, never acos (sign-safe).
    const double cross = in.x() * outgoing.y() - in.y() * outgoing.x();
    const double dot = in.dot(outgoing);
    out[l] = (cross == 0.0 && dot == 0.0) ? 0.0 : normalizeAngle(std::atan2(cross, dot));
  }
}
}  // namespace

std::vector<double> signedDeltaAngles(const Polyline2& points) {
  std::vector<double> out;
  signedDeltaAnglesInto(points, out);
  return out;
}

void absoluteDeltaAnglesInto(const Polyline2& points, std::vector<double>& out) {
  signedDeltaAnglesInto(points, out);
  for (double& a : out) a = std::abs(a);
}

std::vector<double> absoluteDeltaAngles(const Polyline2& points) {
  std::vector<double> out;
  absoluteDeltaAnglesInto(points, out);
  return out;
}

std::vector<Eigen::Vector2d> polylineTangents(const Polyline2& points) {
  std::vector<Eigen::Vector2d> out(points.size(), Eigen::Vector2d::UnitX());
  if (points.size() < 2) return out;
  for (std::size_t l = 0; l < points.size(); ++l) {
    const std::size_t prev = l == 0 ? 0 : l - 1;
    const std::size_t next = std::min(l + 1, points.size() - 1);
    const Eigen::Vector2d d = points[next] - points[prev];
    const double n = d.norm();
    if (n > 0.0) out[l] = d / n;
  }
  return out;
}

std::array<Eigen::Vector2d, 2> outwardEndDirections(const Polyline2& points) {
  const std::size_t n = points.size();
  return {(points[0] - points[1]).normalized(), (points[n - 1] - points[n - 2]).normalized()};
}

}  // namespace lanegeo::core
