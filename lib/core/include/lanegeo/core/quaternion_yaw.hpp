// The planar yaw of a 3-D rotation given as a quaternion (TUM trajectories, ROS poses).
#pragma once

#include <cmath>

#include "lanegeo/core/se2.hpp"

namespace lanegeo::core {

/// Yaw (rad, in (-pi, pi]) of the rotation given by a quaternion (need not be unit, must
/// be non-zero). The one conversion used by the TUM reader and the DDS edge alike.
inline double yawFromQuaternion(double qx, double qy, double qz, double qw) {
  // Yaw of the ZYX Euler decomposition: atan2(2 (w z + x y), 1 - 2 (y^2 + z^2)), written
  // with the squared norm so a non-unit quaternion gives the same angle.
  const double n2 = qx * qx + qy * qy + qz * qz + qw * qw;
  return normalizeAngle(std::atan2(2.0 * (qw * qz + qx * qy), n2 - 2.0 * (qy * qy + qz * qz)));
}

}  // namespace lanegeo::core
