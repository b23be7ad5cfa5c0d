// The lane markings seen in one camera frame, as a dataset line (detections.jsonl) and a
// LaneMarkingArray sample both carry them: the type the I/O and the DDS edge share.
#pragma once

#include <string>
#include <vector>

#include "lanegeo/core/marking.hpp"

namespace lanegeo::core {

struct DetectionFrame {
  double stamp = 0.0;                 // s, same clock as the TUM trajectories
  std::string frame_id = "base_link"; // vehicle frame (x forward, y left)
  std::vector<DetectedMarking> markings;
};

}  // namespace lanegeo::core
