// A planar pose with its rotation evaluated once (the same doubles Pose2::transform
// computes), internal to lanegeo_core.
#pragma once

#include <Eigen/Core>

#include "lanegeo/core/se2.hpp"

namespace lanegeo::core::detail {

struct Frame2 {
  Eigen::Matrix2d r;
  Eigen::Vector2d t;
  explicit Frame2(const Pose2& p) : r(p.rotation()), t(p.translation()) {}
  Eigen::Vector2d transform(const Eigen::Vector2d& v) const { return r * v + t; }
};

}  // namespace lanegeo::core::detail
