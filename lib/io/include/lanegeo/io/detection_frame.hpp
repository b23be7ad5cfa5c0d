// One line of detections.jsonl: the lane markings seen in one camera frame (the core type,
// shared with the DDS edge).
#pragma once

#include "lanegeo/core/detection_frame.hpp"

namespace lanegeo::io {

using core::DetectionFrame;

}  // namespace lanegeo::io
