// Lane markings as polylines: the map's (world frame) and the detections' (vehicle frame).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "lanegeo/core/se2.hpp"

namespace lanegeo::core {

/// Marking type; values match lanegeo_msgs/msg/LaneMarking (UNKNOWN=0, SOLID=1, DASHED=2).
enum class MarkingType : std::uint8_t { Unknown = 0, Solid = 1, Dashed = 2 };

/// A 2-D polyline (metres). Points are kept in the order they were given.
using Polyline2 = std::vector<Eigen::Vector2d>;

/// One lane marking of the map, in the world frame.
struct MapMarking {
  std::uint64_t id = 0;  // stable 64-bit id (e.g. the OSM way id)
  MarkingType type = MarkingType::Unknown;
  Polyline2 points;      // world frame, m
};

/// One detected lane marking, in the vehicle frame (x forward, y left).
struct DetectedMarking {
  MarkingType type = MarkingType::Unknown;
  float confidence = 1.0F;  // [0, 1]
  Polyline2 points;         // vehicle frame, m
};

/// The input of one localisation step.
struct Frame {
  double stamp = 0.0;  // s, capture time of the detections
  Pose2 prior;         // prior ("odometry") pose at `stamp`, world frame
  std::vector<DetectedMarking> markings;
};

}  // namespace lanegeo::core
