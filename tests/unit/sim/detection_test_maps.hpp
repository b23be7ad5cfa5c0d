// Hand-built maps and a noise-free detector config shared by the detection tests.
#pragma once

#include "lanegeo/io/map_data.hpp"
#include "lanegeo/sim/noise_config.hpp"

namespace lanegeo::sim::test_maps {

// A solid line at y = +1.75 and a dashed one (3 m / 6 m) at y = -1.75, x from -100 to 1000.
inline io::MapData twoLines() {
  io::MapData m;
  m.markings.push_back({11, core::MarkingType::Solid, {{-100.0, 1.75}, {1000.0, 1.75}}});
  m.markings.push_back({12, core::MarkingType::Dashed, {{-100.0, -1.75}, {450.0, -1.75}, {1000.0, -1.75}}});
  return m;
}

/// The default detector with every random error off.
inline DetectionNoiseConfig noiseFree() {
  DetectionNoiseConfig c;
  c.point_noise_sigma_m = 0.0;
  c.marking_drop_probability = 0.0;
  c.occlusion_probability = 0.0;
  c.false_positives_max_per_frame = 0;
  c.empty_frame_probability = 0.0;
  return c;
}

}  // namespace lanegeo::sim::test_maps
