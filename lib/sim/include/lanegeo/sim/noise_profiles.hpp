// Named noise profiles. "default" is NoiseConfig{} (noise_config.hpp, unchanged: the drives
// the methods have been judged on). "envelope" is what real detectors and GNSS priors give
// (issue 10): detections every ~1 m with 5 cm noise; a whole marking missed with p 0.15 for
// ~5 frames at a time; occlusion gaps of 2-8 m; 0-2 false positives per frame (short arcs,
// random lines); 5-12 % frames with no detections; 5 % unknown and 2 % wrong type labels;
// double lines reported as one solid line; prior with a Gauss-Markov bias of σ 2.5 m per
// axis, τ 90 s, heading σ 0.4°, at 10 Hz. "stress": the envelope's detections with a prior
// of σ 5 m, τ 45 s, heading σ 1°.
#pragma once

#include <string>
#include <vector>

#include "lanegeo/sim/noise_config.hpp"

namespace lanegeo::sim {

NoiseConfig envelopeNoise();
NoiseConfig stressNoise();

/// "default", "envelope", "stress".
std::vector<std::string> noiseProfileNames();
/// The profile `name`; std::invalid_argument listing the names for an unknown one.
NoiseConfig noiseProfile(const std::string& name);

}  // namespace lanegeo::sim
