#include "lanegeo/sim/trajectory.hpp"

#include <algorithm>
#include <cmath>

#include "lanegeo/sim/rng.hpp"
#include "polyline_ops.hpp"

namespace lanegeo::sim {
namespace {
using geom::Vec2;

struct Samples {
  core::Polyline2 points;
  std::vector<double> limit_mps;
};

// Resampled path with the speed limit of the lane under each sample.
Samples resampleWithLimits(const PlannedRoute& route, const SpeedProfileConfig& config,
                           const std::unordered_map<std::uint64_t, double>& limits) {
  Samples out;
  const auto cum = geom::cumulativeLengths(route.path);
  const double total = cum.back();
  const auto n = static_cast<std::size_t>(std::floor(total / config.path_step_m)) + 1;
  std::size_t seg = 0;
  for (std::size_t i = 0; i <= n; ++i) {
    const double s = std::min(total, static_cast<double>(i) * config.path_step_m);
    while (seg + 2 < cum.size() && cum[seg + 1] <= s) ++seg;
    out.points.push_back(geom::pointAt(route.path, cum, s));
    const std::uint64_t lane = seg < route.segment_lane_ids.size() ? route.segment_lane_ids[seg] : 0;
    const auto it = limits.find(lane);
    out.limit_mps.push_back(it == limits.end() ? config.default_speed_limit_mps : it->second);
    if (s >= total) break;
  }
  return out;
}

// Moving average over +-half_window samples (shrunk symmetrically at the ends).
core::Polyline2 smooth(const core::Polyline2& p, std::size_t half_window) {
  core::Polyline2 out(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::size_t h = std::min({half_window, i, p.size() - 1 - i});
    Vec2 sum = Vec2::Zero();
    for (std::size_t j = i - h; j <= i + h; ++j) sum += p[j];
    out[i] = sum / static_cast<double>(2 * h + 1);
  }
  return out;
}
}  // namespace

Trajectory timeTrajectory(const PlannedRoute& route, const SpeedProfileConfig& config,
                          const std::unordered_map<std::uint64_t, double>& lane_speed_limits_mps,
                          double frame_rate_hz, double start_stamp_s, std::uint64_t seed) {
  Trajectory traj;
  if (route.path.size() < 2 || route.length_m <= 0.0) return traj;
  Rng rng = makeRng(seed, RngStream::Speed);
  // 1. Path samples, smoothed (lane-to-lane kinks), their tangents and curvatures.
  Samples smp = resampleWithLimits(route, config, lane_speed_limits_mps);
  const auto half = static_cast<std::size_t>(std::lround(config.path_smoothing_half_window_m / config.path_step_m));
  const core::Polyline2 pts = smooth(smp.points, half);
  const std::size_t n = pts.size();
  const auto s_of = geom::cumulativeLengths(pts);
  std::vector<double> heading(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 d = pts[std::min(i + 1, n - 1)] - pts[i > 0 ? i - 1 : 0];
    heading[i] = d.norm() > 1e-9 ? geom::angleOf(d) : (i > 0 ? heading[i - 1] : 0.0);
  }
  // 2. Speed limits: lane limit, curvature limit, stops.
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i > 0 ? i - 1 : 0, b = std::min(i + 1, n - 1);
    const double ds = s_of[b] - s_of[a];
    const double kappa = ds > 1e-9 ? std::abs(core::normalizeAngle(heading[b] - heading[a])) / ds : 0.0;
    const double v_curve = kappa > 1e-9 ? std::sqrt(config.max_lateral_accel_mps2 / kappa) : 1e9;
    v[i] = std::min(smp.limit_mps[i], std::max(config.min_speed_mps, v_curve));
  }
  std::vector<double> dwell(n, 0.0);
  for (double s_stop : route.junction_s_m) {
    if (!rng.bernoulli(config.junction_stop_probability)) continue;
    const auto it = std::lower_bound(s_of.begin(), s_of.end(), s_stop);
    const std::size_t i = std::min(static_cast<std::size_t>(it - s_of.begin()), n - 1);
    if (i == 0 || i + 1 >= n) continue;
    v[i] = 0.0;
    dwell[i] = rng.uniform(config.junction_stop_min_s, config.junction_stop_max_s);
    ++traj.junction_stops;
  }
  v.front() = 0.0;
  v.back() = 0.0;
  for (std::size_t i = 1; i < n; ++i) {  // acceleration bound
    v[i] = std::min(v[i], std::sqrt(v[i - 1] * v[i - 1] + 2.0 * config.max_accel_mps2 * (s_of[i] - s_of[i - 1])));
  }
  for (std::size_t i = n - 1; i > 0; --i) {  // deceleration bound
    v[i - 1] = std::min(v[i - 1], std::sqrt(v[i] * v[i] + 2.0 * config.max_decel_mps2 * (s_of[i] - s_of[i - 1])));
  }
  // 3. Time at every sample (a dwell is spent at its sample before moving on).
  std::vector<double> t_arrive(n, 0.0), t_leave(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) {
      const double vs = v[i - 1] + v[i];
      t_arrive[i] = t_leave[i - 1] + (vs > 1e-9 ? 2.0 * (s_of[i] - s_of[i - 1]) / vs : 0.0);
    }
    t_leave[i] = t_arrive[i] + dwell[i];
  }
  traj.duration_s = t_arrive.back();
  // 4. Frames at k / frame_rate_hz: position and yaw interpolated between samples.
  const double dt = 1.0 / frame_rate_hz;
  const auto frames = static_cast<std::size_t>(std::floor(traj.duration_s / dt + 1e-9)) + 1;
  traj.poses.reserve(frames);
  std::size_t i = 0;
  for (std::size_t k = 0; k < frames; ++k) {
    const double t = static_cast<double>(k) * dt;
    while (i + 1 < n && t_arrive[i + 1] <= t) ++i;
    double f = 0.0, speed = v[i];
    if (i + 1 < n && t > t_leave[i]) {  // constant acceleration over the sample interval
      const double ds = s_of[i + 1] - s_of[i];
      const double accel = ds > 1e-12 ? (v[i + 1] * v[i + 1] - v[i] * v[i]) / (2.0 * ds) : 0.0;
      const double tau = std::min(t - t_leave[i], t_arrive[i + 1] - t_leave[i]);
      f = ds > 1e-12 ? std::clamp((v[i] * tau + 0.5 * accel * tau * tau) / ds, 0.0, 1.0) : 1.0;
      speed = std::max(0.0, v[i] + accel * tau);
    }
    const std::size_t j = std::min(i + 1, n - 1);
    const Vec2 p = pts[i] + f * (pts[j] - pts[i]);
    const double yaw = core::normalizeAngle(heading[i] + f * core::normalizeAngle(heading[j] - heading[i]));
    traj.poses.push_back({start_stamp_s + t, {p.x(), p.y(), yaw}});
    traj.speed_mps.push_back(speed);
  }
  return traj;
}

}  // namespace lanegeo::sim
