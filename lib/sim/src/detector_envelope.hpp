// The detector envelope's additions to DetectionSimulator::detect (internal): persistent
// dropouts of whole markings, wrong and unknown type labels, double lines merged into one.
// Every function draws from the RNG only when its feature is on, so the default model's
// draws are unchanged.
#pragma once

#include <cstdint>
#include <vector>

#include "lanegeo/core/marking.hpp"
#include "lanegeo/sim/noise_config.hpp"
#include "lanegeo/sim/rng.hpp"

namespace lanegeo::sim {

/// Dropout state of one map marking: never seen yet, detected, or missed in its last frame.
enum class DropoutState : std::uint8_t { Unseen = 0, Detected = 1, Missed = 2 };

/// Whether a marking visible in this frame is missed, advancing its chain `state`.
/// marking_drop_mean_run_frames <= 1: one Bernoulli draw (the default model). Otherwise a
/// Markov chain with leave probability q = 1 / L from Missed and entry probability
/// r = p q / (1 − p) from Detected (stationary share p); an Unseen marking starts in the
/// stationary distribution.
bool missedThisFrame(DropoutState& state, const DetectionNoiseConfig& config, Rng& rng);

/// Type label errors on the real detections (before false positives are added).
void applyLabelErrors(std::vector<core::DetectedMarking>& detections,
                      const DetectionNoiseConfig& config, Rng& rng);

/// A double line seen as one Solid line: two pieces side by side closer than the merge
/// distance over their whole length become one piece midway between them; a piece lying
/// wholly within the distance of a longer one (a dash beside a solid line) is absorbed into
/// it. No RNG draws.
void mergeDoubleLines(std::vector<core::Polyline2>& pieces, std::vector<core::MarkingType>& types,
                      double merge_distance_m);

}  // namespace lanegeo::sim
