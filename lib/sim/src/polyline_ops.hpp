// Polyline geometry used by the network generator and the drive simulator (internal).
#pragma once

#include <vector>

#include "lanegeo/core/marking.hpp"

namespace lanegeo::sim::geom {

using core::Polyline2;
using Vec2 = Eigen::Vector2d;

inline Vec2 leftNormal(const Vec2& dir) { return {-dir.y(), dir.x()}; }
inline Vec2 unitFromAngle(double a) { return {std::cos(a), std::sin(a)}; }
inline double angleOf(const Vec2& v) { return std::atan2(v.y(), v.x()); }

/// s_k = arc length from the first point to point k.
std::vector<double> cumulativeLengths(const Polyline2& line);
double length(const Polyline2& line);

/// Point at arc length s (clamped to [0, length]); `cum` from cumulativeLengths(line).
Vec2 pointAt(const Polyline2& line, const std::vector<double>& cum, double s);
/// Unit tangent of the segment containing arc length s.
Vec2 tangentAt(const Polyline2& line, const std::vector<double>& cum, double s);

/// The part between arc lengths s0 < s1 (clamped), with interpolated end points.
Polyline2 subLine(const Polyline2& line, const std::vector<double>& cum, double s0, double s1);

/// Parallel line at signed distance `offset_m` (positive = left of the direction of travel).
Polyline2 offsetLine(const Polyline2& line, double offset_m);

Polyline2 reversedLine(const Polyline2& line);

/// Cubic Bezier from p0 (heading dir0) to p1 (heading dir1) sampled every ~step_m. The control
/// arms follow the circular-arc rule (4/3) tan(phi/4) r for the turning angle phi; a straight
/// continuation degenerates to a straight line.
Polyline2 bezierConnector(const Vec2& p0, const Vec2& dir0, const Vec2& p1, const Vec2& dir1,
                          double step_m);

/// A road alignment through `corners`: straight between them, each interior corner rounded
/// by a circular arc of `radii[k]` (k = interior corner index), sampled every ~step_m.
Polyline2 filletedPath(const std::vector<Vec2>& corners, const std::vector<double>& radii,
                       double step_m);

/// Resamples at a fixed arc-length step (the last point is kept).
Polyline2 resample(const Polyline2& line, double step_m);

}  // namespace lanegeo::sim::geom
