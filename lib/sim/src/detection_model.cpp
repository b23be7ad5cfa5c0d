#include "lanegeo/sim/detection_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "detector_envelope.hpp"
#include "false_positives.hpp"
#include "polyline_ops.hpp"

namespace lanegeo::sim {
namespace {
using geom::Vec2;

std::int64_t cellKey(std::int64_t cx, std::int64_t cy) { return cx * 4000037LL + cy; }

void require(bool ok, const char* field, const char* rule) {
  if (!ok) throw std::invalid_argument(std::string("DetectionNoiseConfig.") + field + ": must be " + rule);
}

void validate(const DetectionNoiseConfig& c) {
  auto prob = [](double p) { return p >= 0.0 && p <= 1.0; };
  require(c.min_x_m >= 0.0 && c.max_x_m > c.min_x_m && c.max_x_m <= 500.0, "min_x_m/max_x_m",
          "0 <= min_x_m < max_x_m <= 500");
  require(c.max_abs_y_m > 0.0 && c.max_abs_y_m <= 500.0, "max_abs_y_m", "in (0, 500]");
  require(c.point_spacing_m >= 0.05 && c.point_spacing_m <= 50.0, "point_spacing_m", "in [0.05, 50]");
  require(c.point_noise_sigma_m >= 0.0 && c.point_noise_sigma_m <= 10.0, "point_noise_sigma_m", "in [0, 10]");
  require(c.min_piece_length_m >= 0.0, "min_piece_length_m", ">= 0");
  require(prob(c.marking_drop_probability), "marking_drop_probability", "in [0, 1]");
  require(prob(c.occlusion_probability), "occlusion_probability", "in [0, 1]");
  require(c.occlusion_min_length_m >= 0.0 && c.occlusion_max_length_m >= c.occlusion_min_length_m,
          "occlusion_min_length_m", ">= 0 and <= occlusion_max_length_m");
  require(c.false_positives_min_per_frame >= 0 && c.false_positives_max_per_frame >= c.false_positives_min_per_frame &&
              c.false_positives_max_per_frame <= 100,
          "false_positives_min_per_frame", ">= 0 and <= false_positives_max_per_frame <= 100");
  require(prob(c.false_positive_parallel_fraction), "false_positive_parallel_fraction", "in [0, 1]");
  require(c.parallel_offset_min_m >= 0.0 && c.parallel_offset_max_m >= c.parallel_offset_min_m,
          "parallel_offset_min_m", ">= 0 and <= parallel_offset_max_m");
  require(c.false_positive_min_length_m > 0.0 && c.false_positive_max_length_m >= c.false_positive_min_length_m,
          "false_positive_min_length_m", "> 0 and <= false_positive_max_length_m");
  require(prob(c.empty_frame_probability), "empty_frame_probability", "in [0, 1]");
  require(prob(c.confidence_min), "confidence_min", "in [0, 1]");
  require(c.marking_drop_mean_run_frames >= 1.0 && c.marking_drop_mean_run_frames <= 1e6,
          "marking_drop_mean_run_frames", "in [1, 1e6]");
  require(c.marking_drop_mean_run_frames <= 1.0 || c.marking_drop_probability < 1.0,
          "marking_drop_probability", "< 1 with persistent dropouts");
  require(prob(c.empty_frame_probability_max), "empty_frame_probability_max", "in [0, 1]");
  require(prob(c.label_unknown_probability) && prob(c.label_wrong_probability) &&
              c.label_unknown_probability + c.label_wrong_probability <= 1.0,
          "label_unknown_probability", "in [0, 1], and with label_wrong_probability <= 1");
  require(c.double_line_merge_distance_m >= 0.0 && c.double_line_merge_distance_m <= 5.0,
          "double_line_merge_distance_m", "in [0, 5]");
}

// Liang-Barsky: the parameter range [t0, t1] of segment a->b inside the box; false if none.
bool clipToBox(const Vec2& a, const Vec2& b, const DetectionNoiseConfig& c, double& t0, double& t1) {
  t0 = 0.0;
  t1 = 1.0;
  const Vec2 d = b - a;
  const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const double q[4] = {a.x() - c.min_x_m, c.max_x_m - a.x(), a.y() + c.max_abs_y_m, c.max_abs_y_m - a.y()};
  for (int k = 0; k < 4; ++k) {
    if (std::abs(p[k]) < 1e-12) {
      if (q[k] < 0.0) return false;
      continue;
    }
    const double r = q[k] / p[k];
    if (p[k] < 0.0) t0 = std::max(t0, r); else t1 = std::min(t1, r);
    if (t0 > t1) return false;
  }
  return true;
}
}  // namespace

DetectionSimulator::DetectionSimulator(const io::MapData& map, const DashPatternTable& dashes,
                                       const DetectionNoiseConfig& config, std::uint64_t seed)
    : map_(map), config_(config), empty_probability_(config.empty_frame_probability) {
  validate(config);
  if (config.empty_frame_probability_max > config.empty_frame_probability) {
    Rng envelope_rng = makeRng(seed, RngStream::Envelope);
    empty_probability_ = envelope_rng.uniform(config.empty_frame_probability, config.empty_frame_probability_max);
  }
  Rng phase_rng = makeRng(seed, RngStream::DashPhase);
  const std::size_t n = map.markings.size();
  dropout_.assign(n, DropoutState::Unseen);
  cum_.resize(n);
  pattern_.resize(n);
  phase_m_.assign(n, 0.0);
  for (std::size_t m = 0; m < n; ++m) {
    const auto& pts = map.markings[m].points;
    cum_[m] = geom::cumulativeLengths(pts);
    pattern_[m] = dashes.forMarking(map.markings[m].id);
    phase_m_[m] = phase_rng.uniform(0.0, pattern_[m].period_m());  // drawn for every marking: stable
    for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
      const Vec2 lo = pts[k].cwiseMin(pts[k + 1]), hi = pts[k].cwiseMax(pts[k + 1]);
      const auto x0 = static_cast<std::int64_t>(std::floor(lo.x() / cell_m_));
      const auto x1 = static_cast<std::int64_t>(std::floor(hi.x() / cell_m_));
      const auto y0 = static_cast<std::int64_t>(std::floor(lo.y() / cell_m_));
      const auto y1 = static_cast<std::int64_t>(std::floor(hi.y() / cell_m_));
      for (std::int64_t cx = x0; cx <= x1; ++cx) {
        for (std::int64_t cy = y0; cy <= y1; ++cy) {
          cells_[cellKey(cx, cy)].push_back({static_cast<std::uint32_t>(m), static_cast<std::uint32_t>(k)});
        }
      }
    }
  }
}

std::vector<VisiblePiece> DetectionSimulator::visiblePieces(const core::Pose2& pose) const {
  // 1. Candidate segments: cells under the bounding box of the visible area.
  const Vec2 corners[4] = {pose.transform({config_.min_x_m, -config_.max_abs_y_m}),
                           pose.transform({config_.min_x_m, config_.max_abs_y_m}),
                           pose.transform({config_.max_x_m, -config_.max_abs_y_m}),
                           pose.transform({config_.max_x_m, config_.max_abs_y_m})};
  Vec2 lo = corners[0], hi = corners[0];
  for (const Vec2& c : corners) { lo = lo.cwiseMin(c); hi = hi.cwiseMax(c); }
  std::vector<SegmentRef> cand;
  for (auto cx = static_cast<std::int64_t>(std::floor(lo.x() / cell_m_)); cx <= static_cast<std::int64_t>(std::floor(hi.x() / cell_m_)); ++cx) {
    for (auto cy = static_cast<std::int64_t>(std::floor(lo.y() / cell_m_)); cy <= static_cast<std::int64_t>(std::floor(hi.y() / cell_m_)); ++cy) {
      const auto it = cells_.find(cellKey(cx, cy));
      if (it != cells_.end()) cand.insert(cand.end(), it->second.begin(), it->second.end());
    }
  }
  std::sort(cand.begin(), cand.end(), [](const SegmentRef& a, const SegmentRef& b) {
    return a.marking != b.marking ? a.marking < b.marking : a.segment < b.segment;
  });
  cand.erase(std::unique(cand.begin(), cand.end(), [](const SegmentRef& a, const SegmentRef& b) {
               return a.marking == b.marking && a.segment == b.segment; }), cand.end());
  // 2. Clip each segment to the visible box (vehicle frame); merge into arc-length intervals.
  const core::Pose2 inv = pose.inverse();
  std::vector<VisiblePiece> inside;
  for (const SegmentRef& r : cand) {
    const auto& pts = map_.markings[r.marking].points;
    const auto& cum = cum_[r.marking];
    double t0 = 0.0, t1 = 1.0;
    if (!clipToBox(inv.transform(pts[r.segment]), inv.transform(pts[r.segment + 1]), config_, t0, t1)) continue;
    const double len = cum[r.segment + 1] - cum[r.segment];
    const double s0 = cum[r.segment] + t0 * len, s1 = cum[r.segment] + t1 * len;
    if (!inside.empty() && inside.back().marking_index == r.marking && s0 <= inside.back().s_end_m + 1e-9) {
      inside.back().s_end_m = std::max(inside.back().s_end_m, s1);
    } else {
      inside.push_back({r.marking, s0, s1});
    }
  }
  // 3. Dashed markings: keep the painted dashes [phase + k P, phase + k P + dash].
  std::vector<VisiblePiece> painted;
  for (const VisiblePiece& p : inside) {
    if (map_.markings[p.marking_index].type != core::MarkingType::Dashed) {
      painted.push_back(p);
      continue;
    }
    const DashPattern& dp = pattern_[p.marking_index];
    const double period = dp.period_m(), phase = phase_m_[p.marking_index];
    const double k_first = std::floor((p.s_begin_m - phase) / period);
    for (double k = k_first; k < k_first + 1000.0; k += 1.0) {
      const double d0 = phase + k * period, d1 = d0 + dp.dash_length_m;
      if (d0 >= p.s_end_m) break;
      const double b = std::max(d0, p.s_begin_m), e = std::min(d1, p.s_end_m);
      if (e > b) painted.push_back({p.marking_index, b, e});
    }
  }
  return painted;
}

io::MapData DetectionSimulator::mapWithPaintedDashes() const {
  io::MapData out;
  out.lanes = map_.lanes;
  out.warnings = map_.warnings;
  std::uint64_t next_id = 1;
  for (const core::MapMarking& m : map_.markings) next_id = std::max(next_id, m.id + 1);
  for (std::size_t m = 0; m < map_.markings.size(); ++m) {
    const core::MapMarking& marking = map_.markings[m];
    const DashPattern& dp = pattern_[m];
    // Not dashed, or nothing to cut (no length, no period): kept as it is.
    if (marking.type != core::MarkingType::Dashed || marking.points.size() < 2 ||
        !(dp.period_m() > 0.0) || !(cum_[m].back() > 0.0)) {
      out.markings.push_back(marking);
      continue;
    }
    const double length = cum_[m].back(), period = dp.period_m(), phase = phase_m_[m];
    // Dashes [phase + k P, phase + k P + dash] clipped to [0, length], k from the one that
    // may overlap the start; bounded by the marking's length.
    const auto dashes = static_cast<std::int64_t>(std::ceil(length / period)) + 2;
    for (std::int64_t k = -1; k < dashes; ++k) {
      const double d0 = std::max(0.0, phase + static_cast<double>(k) * period);
      const double d1 = std::min(length, phase + static_cast<double>(k) * period + dp.dash_length_m);
      if (d1 - d0 < config_.min_piece_length_m) continue;
      core::MapMarking dash;
      dash.id = next_id++;
      dash.type = core::MarkingType::Dashed;
      dash.points = geom::subLine(marking.points, cum_[m], d0, d1);
      out.markings.push_back(std::move(dash));
    }
  }
  return out;
}

core::Polyline2 DetectionSimulator::sample(std::size_t marking, double s0, double s1, const core::Pose2& pose) const {
  const auto& pts = map_.markings[marking].points;
  const double len = s1 - s0;
  const auto n = static_cast<std::size_t>(std::max(1.0, std::round(len / config_.point_spacing_m))) + 1;
  const core::Pose2 inv = pose.inverse();
  core::Polyline2 out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = s0 + len * static_cast<double>(i) / static_cast<double>(n - 1);
    out.push_back(inv.transform(geom::pointAt(pts, cum_[marking], s)));
  }
  return out;
}

io::DetectionFrame DetectionSimulator::detect(double stamp, const core::Pose2& true_pose, Rng& rng) const {
  io::DetectionFrame frame;
  frame.stamp = stamp;
  if (rng.bernoulli(empty_probability_)) return frame;  // nothing reported at all
  const std::vector<VisiblePiece> pieces = visiblePieces(true_pose);
  std::vector<core::Polyline2> clean;  // noise-free real detections (for parallel false positives)
  std::vector<core::MarkingType> clean_type;
  for (std::size_t a = 0; a < pieces.size();) {
    std::size_t b = a;
    while (b < pieces.size() && pieces[b].marking_index == pieces[a].marking_index) ++b;
    const std::size_t m = pieces[a].marking_index;
    // 1. Whole marking missed; 2. one occlusion gap somewhere along its visible stretch.
    const bool dropped = missedThisFrame(dropout_[m], config_, rng);
    double gap0 = 0.0, gap1 = -1.0;
    if (rng.bernoulli(config_.occlusion_probability)) {
      const double centre = rng.uniform(pieces[a].s_begin_m, pieces[b - 1].s_end_m);
      const double half = 0.5 * rng.uniform(config_.occlusion_min_length_m, config_.occlusion_max_length_m);
      gap0 = centre - half;
      gap1 = centre + half;
    }
    for (std::size_t k = a; k < b && !dropped; ++k) {
      const double s0 = pieces[k].s_begin_m, s1 = pieces[k].s_end_m;
      const std::pair<double, double> parts[2] = {{s0, std::min(s1, gap0)}, {std::max(s0, gap1), s1}};
      const bool occluded = gap1 > gap0 && gap1 > s0 && gap0 < s1;
      for (int q = 0; q < (occluded ? 2 : 1); ++q) {
        const double p0 = occluded ? parts[q].first : s0, p1 = occluded ? parts[q].second : s1;
        if (p1 - p0 < config_.min_piece_length_m || p1 - p0 <= 1e-6) continue;
        clean.push_back(sample(m, p0, p1, true_pose));
        clean_type.push_back(map_.markings[m].type);
      }
    }
    a = b;
  }
  // 3. A double line seen as one; 4. point noise and label errors; 5. false positives;
  // 6. shuffle (no order gives the false ones away).
  mergeDoubleLines(clean, clean_type, config_.double_line_merge_distance_m);
  for (std::size_t k = 0; k < clean.size(); ++k) {
    core::DetectedMarking d;
    d.type = clean_type[k];
    d.confidence = static_cast<float>(rng.uniform(config_.confidence_min, 1.0));
    d.points = clean[k];
    for (auto& p : d.points) p += rng.normal2(config_.point_noise_sigma_m);
    frame.markings.push_back(std::move(d));
  }
  applyLabelErrors(frame.markings, config_, rng);
  appendFalsePositives(clean, config_, rng, frame.markings);
  for (std::size_t k = frame.markings.size(); k > 1; --k) std::swap(frame.markings[k - 1], frame.markings[rng.index(k)]);
  return frame;
}

}  // namespace lanegeo::sim
