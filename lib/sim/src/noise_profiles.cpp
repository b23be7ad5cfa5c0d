#include "lanegeo/sim/noise_profiles.hpp"

#include <stdexcept>

namespace lanegeo::sim {

NoiseConfig envelopeNoise() {
  NoiseConfig n;
  // Prior: the default's GNSS-like bias (σ 2.5 m, τ 90 s, heading σ 0.4°), stepped at every
  // 10 Hz frame (bias_update_period_s 0).
  n.odometry.bias_translation_sigma_m = 2.5;
  n.odometry.bias_translation_correlation_time_s = 90.0;
  n.odometry.bias_heading_sigma_deg = 0.4;
  n.odometry.bias_heading_correlation_time_s = 90.0;
  DetectionNoiseConfig& d = n.detections;
  d.point_spacing_m = 1.0;
  d.point_noise_sigma_m = 0.05;
  d.marking_drop_probability = 0.15;
  d.marking_drop_mean_run_frames = 5.0;
  d.occlusion_min_length_m = 2.0;
  d.occlusion_max_length_m = 8.0;
  d.false_positives_min_per_frame = 0;
  d.false_positives_max_per_frame = 2;
  d.false_positive_min_length_m = 2.0;  // short arcs and random lines
  d.false_positive_max_length_m = 10.0;
  d.empty_frame_probability = 0.05;
  d.empty_frame_probability_max = 0.12;
  d.label_unknown_probability = 0.05;
  d.label_wrong_probability = 0.02;
  d.double_line_merge_distance_m = 0.5;  // double lines are 0.1-0.3 m apart
  return n;
}

NoiseConfig stressNoise() {
  NoiseConfig n = envelopeNoise();
  n.odometry.bias_translation_sigma_m = 5.0;
  n.odometry.bias_translation_correlation_time_s = 45.0;
  n.odometry.bias_heading_sigma_deg = 1.0;
  n.odometry.bias_heading_correlation_time_s = 45.0;
  return n;
}

std::vector<std::string> noiseProfileNames() { return {"default", "envelope", "stress"}; }

NoiseConfig noiseProfile(const std::string& name) {
  if (name == "default") return NoiseConfig{};
  if (name == "envelope") return envelopeNoise();
  if (name == "stress") return stressNoise();
  throw std::invalid_argument("unknown noise profile '" + name +
                              "'; valid profiles: default, envelope, stress");
}

}  // namespace lanegeo::sim
