#include "lanegeo/core/tracking_state.hpp"

#include <cmath>
#include <stdexcept>

namespace lanegeo::core {

void validateStateConfig(const StateConfig& c) {
  const auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("LocalizerConfig: state." + what);
  };
  require(c.min_inliers >= 3, "min_inliers must be >= 3");
  require(std::isfinite(c.min_inlier_ratio) && c.min_inlier_ratio > 0.0 && c.min_inlier_ratio <= 1.0,
          "min_inlier_ratio must be in (0, 1]");
  require(c.min_inliers_floor >= 3 && c.min_inliers_floor <= c.min_inliers,
          "min_inliers_floor must be in [3, state.min_inliers]");
  require(c.init_frames >= 1, "init_frames must be >= 1");
  require(c.init_fallback_frames >= c.init_frames, "init_fallback_frames must be >= state.init_frames");
  require(c.degrade_after_frames >= 1, "degrade_after_frames must be >= 1");
  require(c.lost_after_frames > c.degrade_after_frames,
          "lost_after_frames must exceed state.degrade_after_frames");
  require(c.recover_after_frames >= 1, "recover_after_frames must be >= 1");
  require(std::isfinite(c.lost_search_scale) && c.lost_search_scale >= 1.0,
          "lost_search_scale must be >= 1");
  require(std::isfinite(c.warm_start_search_scale) && c.warm_start_search_scale > 0.0 &&
              c.warm_start_search_scale <= 1.0,
          "warm_start_search_scale must be in (0, 1]");
}

bool enoughAssociations(std::size_t associations, std::size_t detection_points,
                        const StateConfig& c) {
  if (associations >= c.min_inliers) return true;
  return associations >= c.min_inliers_floor &&
         static_cast<double>(associations) >= c.min_inlier_ratio * static_cast<double>(detection_points);
}

void TrackingStateMachine::reset() {
  state_ = TrackingState::Initializing;
  good_total_ = bad_run_ = good_run_ = frames_in_doubt_ = 0;
}

TrackingState TrackingStateMachine::update(FrameQuality quality, bool reacquired,
                                           bool reacquisition_used) {
  if (quality == FrameQuality::Good) {
    ++good_total_;
    ++good_run_;
    bad_run_ = 0;
  } else if (quality == FrameQuality::Bad) {
    ++bad_run_;
    good_run_ = 0;
  }
  const StateConfig& s = config_;
  const std::size_t init_needed =
      reacquisition_used && s.init_requires_reacquisition ? s.init_fallback_frames : s.init_frames;
  if (reacquired) {
    state_ = TrackingState::Tracking;
    bad_run_ = 0;
  } else if (bad_run_ >= s.lost_after_frames) {
    state_ = TrackingState::Lost;
  } else if (bad_run_ >= s.degrade_after_frames && state_ != TrackingState::Lost) {
    state_ = TrackingState::Degraded;
  } else if ((state_ == TrackingState::Degraded || state_ == TrackingState::Lost) &&
             good_run_ >= s.recover_after_frames) {
    state_ = TrackingState::Tracking;
  } else if (state_ == TrackingState::Initializing && good_total_ >= init_needed) {
    state_ = TrackingState::Tracking;
  }
  frames_in_doubt_ = state_ == TrackingState::Tracking ? 0 : frames_in_doubt_ + 1;
  return state_;
}

std::string TrackingStateMachine::describe() const {
  switch (state_) {
    case TrackingState::Degraded:
      return "DEGRADED after " + std::to_string(bad_run_) +
             " bad frames (too few associations, no map or ΔT* at the search bound): full search area";
    case TrackingState::Lost:
      return "LOST after " + std::to_string(bad_run_) + " bad frames: widened search area, re-acquiring";
    case TrackingState::Initializing:
      return "INITIALIZING: " + std::to_string(good_total_) + " good frames, awaiting an unambiguous re-acquisition";
    case TrackingState::Tracking: break;
  }
  return "";
}

}  // namespace lanegeo::core
