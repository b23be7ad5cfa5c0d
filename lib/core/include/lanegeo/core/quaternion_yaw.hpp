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
  double n2 = qx * qx + qy * qy + qz * qz + qw * qw;
  if (!(n2 >= 1e-150 && n2 <= 1e150)) {
    // Components so large (or small) that their squares overflow (underflow): the angle
    // depends only on their ratios, so scale by the largest first. A TUM line or an
    // Odometry sample with qz = 1e200 gave a NaN yaw (tests/fuzz, fuzz_tum). Quaternions
    // of ordinary size never come here: their yaw is unchanged to the bit.
    const double m = std::fmax(std::fmax(std::fabs(qx), std::fabs(qy)), std::fmax(std::fabs(qz), std::fabs(qw)));
    if (m > 0.0 && std::isfinite(m)) {
      qx /= m;
      qy /= m;
      qz /= m;
      qw /= m;
      n2 = qx * qx + qy * qy + qz * qz + qw * qw;
    }
  }
  return normalizeAngle(std::atan2(2.0 * (qw * qz + qx * qy), n2 - 2.0 * (qy * qy + qz * qz)));
}

}  // namespace lanegeo::core
