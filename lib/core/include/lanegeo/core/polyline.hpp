// Polyline utilities: cleaning (non-finite, duplicate points), fixed-step resampling,
// signed / absolute delta angles between adjacent segments (the Δα of DA-LMR, Eq. 6).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "lanegeo/core/marking.hpp"

namespace lanegeo::core {

/// What cleanPolyline removed (reported to callers as data, never printed).
struct CleanedPolyline {
  Polyline2 points;
  std::size_t dropped_non_finite = 0;  // points with NaN/Inf coordinates
  std::size_t dropped_duplicates = 0;  // points closer than min_segment_m to their predecessor
};

/// Drops non-finite points and points closer than `min_segment_m` (m) to the previously kept
/// point, so that no zero-length segment survives. Order is preserved.
CleanedPolyline cleanPolyline(const Polyline2& in, double min_segment_m);
/// The same into `out` (cleared first; its capacity is kept: no allocation once it is large
/// enough). Returns what was dropped; `out.points` is unused.
CleanedPolyline cleanPolylineInto(const Polyline2& in, double min_segment_m, Polyline2& out);

/// Total arc length (m).
double polylineLength(const Polyline2& points);

/// Resamples at a fixed arc-length step (m): points at s = 0, step, 2 step, ... and the end
/// point when the remainder exceeds step / 2 (so no segment is shorter than step / 2 except
/// when the whole polyline is). At most `max_points` points are produced (the rest of the
/// polyline is cut). Input must be clean (see cleanPolyline); step must be > 0.
Polyline2 resamplePolyline(const Polyline2& points, double step_m, std::size_t max_points);
/// The same into `out` (cleared first, capacity kept).
void resamplePolylineInto(const Polyline2& points, double step_m, std::size_t max_points, Polyline2& out);

/// Signed turn angle (rad, in (-pi, pi], counter-clockwise positive) at every point between
/// the incoming and outgoing segment; 0 at both end points. Same size as the input.
std::vector<double> signedDeltaAngles(const Polyline2& points);

/// |signedDeltaAngles| (rad, in [0, pi]): independent of the direction the polyline is drawn.
std::vector<double> absoluteDeltaAngles(const Polyline2& points);
/// The same into `out` (resized to the input's size, capacity kept).
void absoluteDeltaAnglesInto(const Polyline2& points, std::vector<double>& out);

/// Unit tangent at every point: direction of (p[l+1] - p[l-1]); one-sided at the ends.
std::vector<Eigen::Vector2d> polylineTangents(const Polyline2& points);

/// Unit directions pointing out of the line at its first and last point (p0 - p1 and
/// p[n-1] - p[n-2]). Input must be clean with at least 2 points.
std::array<Eigen::Vector2d, 2> outwardEndDirections(const Polyline2& points);

}  // namespace lanegeo::core
