// Wall time of the Localizer's steps (Estimate::timings), internal to lanegeo_core.
#pragma once

#include <chrono>

namespace lanegeo::core::detail {

using StepClock = std::chrono::steady_clock;

inline double msSince(StepClock::time_point t) {
  return std::chrono::duration<double, std::milli>(StepClock::now() - t).count();
}

}  // namespace lanegeo::core::detail
