#include "lanegeo/core/reacquisition.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace lanegeo::core {

void validateReacquisitionConfig(const ReacquisitionConfig& c) {
  const auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("LocalizerConfig: reacquisition." + what);
  };
  const auto pos = [](double v) { return std::isfinite(v) && v > 0.0; };
  require(c.period_frames >= 1, "period_frames must be >= 1");
  require(c.min_points >= 3, "min_points must be >= 3");
  require(c.max_points >= c.min_points, "max_points must be >= reacquisition.min_points");
  require(pos(c.initial_extent_m), "initial_extent_m must be > 0");
  require(std::isfinite(c.growth_m_per_s) && c.growth_m_per_s >= 0.0, "growth_m_per_s must be >= 0");
  require(pos(c.max_extent_m) && c.max_extent_m >= c.initial_extent_m,
          "max_extent_m must be >= reacquisition.initial_extent_m");
  require(std::isfinite(c.yaw_extent_rad) && c.yaw_extent_rad >= 0.0 && c.yaw_extent_rad < 1.5,
          "yaw_extent_rad must be in [0, 1.5)");
  require(pos(c.coarse_step_m), "coarse_step_m must be > 0");
  require(pos(c.max_yaw_step_rad), "max_yaw_step_rad must be > 0");
  require(c.max_hypotheses >= 1, "max_hypotheses must be >= 1");
  require(c.max_seeds >= 1, "max_seeds must be >= 1");
  require(pos(c.inlier_radius_m), "inlier_radius_m must be > 0");
  require(pos(c.fine_step_m) && c.fine_step_m <= c.coarse_step_m, "fine_step_m must be in (0, coarse_step_m]");
  require(pos(c.fine_inlier_m), "fine_inlier_m must be > 0");
  require(pos(c.field_cell_m), "field_cell_m must be > 0");
  require(std::isfinite(c.min_matched_fraction) && c.min_matched_fraction >= 0.0 && c.min_matched_fraction <= 1.0,
          "min_matched_fraction must be in [0, 1]");
  require(std::isfinite(c.ambiguity_margin) && c.ambiguity_margin >= 0.0, "ambiguity_margin must be >= 0");
  require(pos(c.distinct_m), "distinct_m must be > 0");
  require(std::isfinite(c.ridge_max_angle_rad) && c.ridge_max_angle_rad > 0.0 && c.ridge_max_angle_rad <= 1.5708,
          "ridge_max_angle_rad must be in (0, pi/2]");
}

namespace {

struct Hypothesis {
  double sum = 0.0;
  double yaw = 0.0;
  Eigen::Vector2d t = Eigen::Vector2d::Zero();  // shift of the centroid (vehicle frame of x̄)
};

/// A lattice of hypotheses: yaw = yaw0 + i·yaw_step, t = t0 + (ix, iy)·step.
struct Lattice {
  double yaw0 = 0.0, yaw_step = 0.0, step = 0.0;
  Eigen::Vector2d t0 = Eigen::Vector2d::Zero();
};
struct Cell {
  long i = 0, ix = 0, iy = 0;  // lattice indices
  bool operator<(const Cell& o) const {
    return i != o.i ? i < o.i : ix != o.ix ? ix < o.ix : iy < o.iy;
  }
  bool operator==(const Cell& o) const { return i == o.i && ix == o.ix && iy == o.iy; }
};

/// Every cell of the box |i| ≤ n_yaw, |ix|, |iy| ≤ n_t, sorted.
std::vector<Cell> box(long n_yaw, long n_t) {
  std::vector<Cell> cells;
  cells.reserve(static_cast<std::size_t>((2 * n_yaw + 1) * (2 * n_t + 1) * (2 * n_t + 1)));
  for (long i = -n_yaw; i <= n_yaw; ++i)
    for (long ix = -n_t; ix <= n_t; ++ix)
      for (long iy = -n_t; iy <= n_t; ++iy) cells.push_back({i, ix, iy});
  return cells;
}

/// Scores the cells (sorted by yaw index); returns the hypotheses within `margin_sum` of
/// the best, best first.
std::vector<Hypothesis> score(const std::vector<DalmrPoint>& pts, const Eigen::Vector2d& c,
                              const Pose2& predicted, const Lattice& g, const std::vector<Cell>& cells,
                              const DistanceField& field, double tau, double margin_sum,
                              std::size_t* scored) {
  const auto cap2 = static_cast<float>(tau * tau);
  std::vector<Hypothesis> near;
  double best = std::numeric_limits<double>::infinity();
  const Eigen::Matrix2d rp = predicted.rotation();
  std::vector<Eigen::Vector2d> w(pts.size());
  long yaw_index = std::numeric_limits<long>::min();
  const auto prune = [&] {
    near.erase(std::remove_if(near.begin(), near.end(),
                              [&](const Hypothesis& h) { return h.sum > best + margin_sum; }),
               near.end());
  };
  for (const Cell& cell : cells) {
    const double yaw = g.yaw0 + static_cast<double>(cell.i) * g.yaw_step;
    if (cell.i != yaw_index) {
      // World position of each point under (yaw, t0): x̄ ⊕ (R(θ)(p - c) + c + t0).
      yaw_index = cell.i;
      const Eigen::Matrix2d r = Pose2{0.0, 0.0, yaw}.rotation();
      for (std::size_t k = 0; k < pts.size(); ++k)
        w[k] = predicted.transform(r * (pts[k].position - c) + c + g.t0);
    }
    const Eigen::Vector2d dt(static_cast<double>(cell.ix) * g.step, static_cast<double>(cell.iy) * g.step);
    const Eigen::Vector2d dw = rp * dt;
    const double bound = best + margin_sum;
    double sum = 0.0;
    for (std::size_t k = 0; k < pts.size() && sum <= bound; ++k)
      sum += static_cast<double>(field.distanceSquared(w[k] + dw, pts[k].type, cap2));
    ++*scored;
    if (sum > bound) continue;
    near.push_back({sum, yaw, g.t0 + dt});
    if (sum < best) {
      best = sum;
      if (near.size() > 4096) prune();  // bounded: drop what the new best excludes
    }
  }
  prune();
  std::sort(near.begin(), near.end(), [](const Hypothesis& a, const Hypothesis& b) { return a.sum < b.sum; });
  return near;
}

/// The correction ΔT of a hypothesis: p ↦ R(θ)(p - c) + c + t = R(θ) p + (c - R(θ) c + t).
Pose2 correctionOf(const Hypothesis& h, const Eigen::Vector2d& c) {
  const Eigen::Vector2d t = c - Pose2{0.0, 0.0, h.yaw}.rotation() * c + h.t;
  return {t.x(), t.y(), normalizeAngle(h.yaw)};
}

}  // namespace

ReacquisitionResult reacquire(const std::vector<DalmrPoint>& all_points, const LaneMap& map,
                              const Pose2& predicted, double extent_m,
                              const ReacquisitionConfig& cfg, DistanceField& field) {
  ReacquisitionResult r;
  r.extent_m = extent_m;
  if (all_points.size() < cfg.min_points) {
    r.reason = "too few stacked detection points (" + std::to_string(all_points.size()) + ")";
    return r;
  }
  // Uniform stride down to max_points, then the centroid and the farthest point from it.
  std::vector<DalmrPoint> pts;
  const std::size_t n = all_points.size(), keep = std::min(n, cfg.max_points);
  for (std::size_t k = 0; k < keep; ++k) pts.push_back(all_points[k * n / keep]);
  r.points = pts.size();
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const DalmrPoint& p : pts) c += p.position;
  c /= static_cast<double>(pts.size());
  double r_max = 1.0, r_far = 0.0;
  for (const DalmrPoint& p : pts) {
    r_max = std::max(r_max, (p.position - c).norm());
    r_far = std::max(r_far, p.position.norm());
  }
  // Coarse lattice (coarse_step_m), coarsened until it is within max_hypotheses.
  Lattice g;
  long n_t = 0, n_yaw = 0;
  g.step = cfg.coarse_step_m;
  for (int guard = 0; guard < 64; ++guard) {
    n_t = static_cast<long>(std::floor(extent_m / g.step));
    const double ys = std::min(cfg.max_yaw_step_rad, g.step / r_max);
    n_yaw = static_cast<long>(std::ceil(cfg.yaw_extent_rad / ys));
    g.yaw_step = n_yaw > 0 ? cfg.yaw_extent_rad / static_cast<double>(n_yaw) : 0.0;
    if (static_cast<std::size_t>((2 * n_yaw + 1) * (2 * n_t + 1) * (2 * n_t + 1)) <= cfg.max_hypotheses) break;
    g.step *= 1.25;
  }
  const double tau = std::max(cfg.inlier_radius_m, 0.75 * g.step);
  const double radius = r_far + extent_m * std::sqrt(2.0) + 3.0 * tau + 1.0;
  const double np = static_cast<double>(pts.size());
  // Level 1 of the pyramid: every other lattice cell in each axis, τ tripled (a cell of
  // level 1 can be off the truth by a whole level-2 step in translation and, at the
  // farthest point, in yaw), the margin doubled; its near-best set seeds level 2, the
  // lattice cells around each seed.
  Lattice g1 = g;
  g1.step = 2.0 * g.step;
  g1.yaw_step = 2.0 * g.yaw_step;
  const double tau1 = 3.0 * tau;
  // One field for the whole attempt, built with the largest τ; each level caps it at its own.
  field.build(map, predicted.translation(), radius, cfg.field_cell_m, std::max(tau1, cfg.fine_inlier_m));
  const std::vector<Hypothesis> seeds = score(pts, c, predicted, g1, box((n_yaw + 1) / 2, (n_t + 1) / 2),
                                              field, tau1, 2.0 * cfg.ambiguity_margin * np * tau1 * tau1,
                                              &r.hypotheses);
  r.seeds = seeds.size();
  std::vector<Cell> cells;
  for (std::size_t k = 0; k < seeds.size() && k < cfg.max_seeds; ++k) {
    const long i = std::lround(seeds[k].yaw / std::max(g.yaw_step, 1e-12));
    const long ix = std::lround(seeds[k].t.x() / g.step), iy = std::lround(seeds[k].t.y() / g.step);
    for (long di = -1; di <= 1; ++di)
      for (long dx = -1; dx <= 1; ++dx)
        for (long dy = -1; dy <= 1; ++dy)
          if (std::abs(i + di) <= n_yaw && std::abs(ix + dx) <= n_t && std::abs(iy + dy) <= n_t)
            cells.push_back({i + di, ix + dx, iy + dy});
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  const double tau2 = tau * tau;
  const std::vector<Hypothesis> near =
      score(pts, c, predicted, g, cells, field, tau, cfg.ambiguity_margin * np * tau2, &r.hypotheses);
  if (near.empty()) {
    r.reason = "no hypothesis scored";
    return r;
  }
  const Hypothesis& best = near.front();
  r.best_score = best.sum / (np * tau2);
  r.runner_up_score = r.best_score + cfg.ambiguity_margin;  // a lower bound unless found below
  if (1.0 - r.best_score < cfg.min_matched_fraction) {
    r.reason = "best hypothesis matches too little (score " + std::to_string(r.best_score) + ")";
    return r;
  }
  // Spread of the near-best set around the best, and its principal direction u.
  Eigen::Matrix2d spread = Eigen::Matrix2d::Zero();
  bool distinct = false;
  for (const Hypothesis& h : near) {
    const Eigen::Vector2d v = h.t - best.t;
    spread += v * v.transpose();
    if (v.norm() >= cfg.distinct_m) {
      if (!distinct) r.runner_up_score = h.sum / (np * tau2);
      distinct = true;
    }
  }
  Hypothesis chosen = best;
  Eigen::Vector2d u = Eigen::Vector2d::UnitX();  // the ridge direction, when there is one
  if (distinct) {
    u = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(spread).eigenvectors().col(1);  // largest
    if (std::abs(u.x()) < std::cos(cfg.ridge_max_angle_rad)) {  // x: the heading of x̄
      r.reason = "ambiguous: hypotheses fitting within " + std::to_string(cfg.ambiguity_margin) +
                 " of the best lie in a row across the road (lanes alike)";
      return r;
    }
    double best_along = std::numeric_limits<double>::infinity();
    for (const Hypothesis& h : near) {
      const Eigen::Vector2d v = h.t - best.t;
      const double across = std::abs(u.x() * v.y() - u.y() * v.x());
      if (across >= cfg.distinct_m) {
        r.reason = "ambiguous: hypotheses " + std::to_string(v.norm()) + " m apart fit within " +
                   std::to_string(cfg.ambiguity_margin) + " of the best";
        return r;
      }
      if (std::abs(h.yaw - best.yaw) > 1.5 * g.yaw_step + 1e-12) continue;
      const double along = std::abs(correctionOf(h, c).translation().dot(u));
      if (along < best_along) {
        best_along = along;
        chosen = h;
      }
    }
    r.along_track_free = true;
  }
  // Fine scan within one coarse step of the chosen hypothesis.
  Lattice f;
  f.yaw0 = chosen.yaw;
  f.t0 = chosen.t;
  f.step = cfg.fine_step_m;
  f.yaw_step = g.yaw_step / 4.0;
  const std::vector<Hypothesis> fine =
      score(pts, c, predicted, f, box(g.yaw_step > 0.0 ? 4 : 0, static_cast<long>(std::ceil(g.step / f.step))),
            field, cfg.fine_inlier_m, 0.0, &r.hypotheses);
  if (!fine.empty() && !r.along_track_free) chosen = fine.front();
  if (!fine.empty() && r.along_track_free) {
    // Keep the along-track position of the coarse choice: only the fine yaw and the fine
    // shift across u are taken (the ridge is flat along u).
    chosen.yaw = fine.front().yaw;
    const Eigen::Vector2d dv = fine.front().t - chosen.t;
    chosen.t += dv - u * u.dot(dv);
  }
  r.correction = correctionOf(chosen, c);
  r.accepted = true;
  r.reason = r.along_track_free ? "re-acquired across the road (along-track ambiguous, kept)"
                                : "re-acquired (unambiguous)";
  return r;
}

}  // namespace lanegeo::core
