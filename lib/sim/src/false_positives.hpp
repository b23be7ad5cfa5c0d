// False-positive detections (internal): copies of real detections shifted sideways (tar seams,
// shadows, worn old paint) and free lines (kerbs, arrows, cracks) inside the visible area.
#pragma once

#include <vector>

#include "lanegeo/core/marking.hpp"
#include "lanegeo/sim/noise_config.hpp"
#include "lanegeo/sim/rng.hpp"

namespace lanegeo::sim {

/// Appends a uniform count in [false_positives_min_per_frame, max] of false polylines (vehicle
/// frame, noisy, clipped to the visible area) to `out`. `real` are the frame's noise-free
/// true detections (vehicle frame); with none, every false positive is a free one.
void appendFalsePositives(const std::vector<core::Polyline2>& real, const DetectionNoiseConfig& config,
                          Rng& rng, std::vector<core::DetectedMarking>& out);

}  // namespace lanegeo::sim
