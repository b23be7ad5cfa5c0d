// One simulated drive: the map, ground truth, the prior ("odometry") and the detections.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lanegeo/core/se2.hpp"
#include "lanegeo/io/detection_frame.hpp"
#include "lanegeo/io/map_data.hpp"
#include "lanegeo/sim/dash_pattern.hpp"

namespace lanegeo::sim {

struct SimulatedDrive {
  io::MapData map;
  std::vector<core::StampedPose> groundtruth;  // 10 Hz along the lane centres
  std::vector<core::StampedPose> odometry;     // same stamps as groundtruth
  std::vector<io::DetectionFrame> detections;  // same stamps as groundtruth
  std::string name;
  // Side information (not part of the dataset files).
  DashPatternTable dash_patterns;           // used to cut the Dashed markings into dashes
  std::vector<std::uint64_t> route_lane_ids;  // lanes driven, in order
  double driven_length_m = 0.0;
  double marked_length_m = 0.0;  // of it along painted markings (route.hpp)
  bool stopped_early = false;  // the lane graph ended before the asked length
  int turnarounds = 0;         // dead ends left by turning onto a nearby lane
  std::vector<std::string> warnings;
};

}  // namespace lanegeo::sim
