// One line of detections.jsonl: the lane markings seen in one camera frame.
#pragma once

#include <string>
#include <vector>

#include "lanegeo/core/marking.hpp"

namespace lanegeo::io {

struct DetectionFrame {
  double stamp = 0.0;                 // s, same clock as the TUM trajectories
  std::string frame_id = "base_link"; // vehicle frame (x forward, y left)
  std::vector<core::DetectedMarking> markings;
};

}  // namespace lanegeo::io
