// The prior pose at an arbitrary stamp: core's prior interpolation under the names the
// offline runner and its tests use (lanegeo/core/prior_interpolation.hpp).
#pragma once

#include "lanegeo/core/prior_interpolation.hpp"

namespace lanegeo::eval {

using core::interpolateBetween;
using core::InterpolatedPose;
using core::interpolatePose;
using core::InterpolationStatus;
using core::PoseInterpolationConfig;
using core::toString;

}  // namespace lanegeo::eval
