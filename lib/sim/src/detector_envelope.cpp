#include "detector_envelope.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lanegeo::sim {
namespace {
using Vec2 = Eigen::Vector2d;

/// The point of polyline `line` nearest to `p` (the first point for a single point).
Vec2 nearestOn(const core::Polyline2& line, const Vec2& p) {
  Vec2 best = line.front();
  double best_d2 = (p - best).squaredNorm();
  for (std::size_t k = 0; k + 1 < line.size(); ++k) {
    const Vec2 d = line[k + 1] - line[k];
    const double len2 = d.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - line[k]).dot(d) / len2, 0.0, 1.0) : 0.0;
    const Vec2 q = line[k] + t * d;
    const double d2 = (p - q).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = q;
    }
  }
  return best;
}

/// Every point of `a` within `d` of `b`.
bool within(const core::Polyline2& a, const core::Polyline2& b, double d) {
  for (const Vec2& p : a)
    if ((nearestOn(b, p) - p).norm() > d) return false;
  return true;
}

core::MarkingType otherType(core::MarkingType t) {
  return t == core::MarkingType::Solid ? core::MarkingType::Dashed : core::MarkingType::Solid;
}
}  // namespace

bool missedThisFrame(DropoutState& state, const DetectionNoiseConfig& c, Rng& rng) {
  const double p = c.marking_drop_probability;
  if (c.marking_drop_mean_run_frames <= 1.0) return rng.bernoulli(p);
  const double leave = 1.0 / c.marking_drop_mean_run_frames;
  const double enter = p >= 1.0 ? 1.0 : std::min(1.0, p * leave / (1.0 - p));
  bool missed = false;
  switch (state) {
    case DropoutState::Unseen: missed = rng.bernoulli(p); break;
    case DropoutState::Detected: missed = rng.bernoulli(enter); break;
    case DropoutState::Missed: missed = !rng.bernoulli(leave); break;
  }
  state = missed ? DropoutState::Missed : DropoutState::Detected;
  return missed;
}

void applyLabelErrors(std::vector<core::DetectedMarking>& detections, const DetectionNoiseConfig& c,
                      Rng& rng) {
  if (c.label_unknown_probability <= 0.0 && c.label_wrong_probability <= 0.0) return;
  for (core::DetectedMarking& d : detections) {
    const double u = rng.uniform();  // one draw: the two errors exclude each other
    if (u < c.label_unknown_probability) {
      d.type = core::MarkingType::Unknown;
    } else if (u < c.label_unknown_probability + c.label_wrong_probability &&
               d.type != core::MarkingType::Unknown) {
      d.type = otherType(d.type);
    }
  }
}

void mergeDoubleLines(std::vector<core::Polyline2>& pieces, std::vector<core::MarkingType>& types,
                      double merge_distance_m) {
  if (merge_distance_m <= 0.0) return;
  std::vector<bool> gone(pieces.size(), false);
  for (std::size_t a = 0; a < pieces.size(); ++a) {
    if (gone[a] || pieces[a].size() < 2) continue;
    for (std::size_t b = a + 1; b < pieces.size(); ++b) {
      if (gone[b] || pieces[b].size() < 2) continue;
      const bool b_along_a = within(pieces[b], pieces[a], merge_distance_m);
      const bool a_along_b = within(pieces[a], pieces[b], merge_distance_m);
      if (!b_along_a && !a_along_b) continue;
      // Side by side over the whole stretch: one line midway. Otherwise the shorter piece
      // (a dash beside a solid line) disappears into the longer one.
      std::size_t stays = a, goes = b;
      if (b_along_a && a_along_b) {
        for (Vec2& p : pieces[a]) p = 0.5 * (p + nearestOn(pieces[b], p));
      } else if (a_along_b) {
        std::swap(stays, goes);
      }
      types[stays] = core::MarkingType::Solid;
      gone[goes] = true;
      if (goes == a) break;
    }
  }
  std::size_t keep = 0;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    if (gone[k]) continue;
    if (keep != k) {  // no self-move: it would empty the piece
      pieces[keep] = std::move(pieces[k]);
      types[keep] = types[k];
    }
    ++keep;
  }
  pieces.resize(keep);
  types.resize(keep);
}

}  // namespace lanegeo::sim
