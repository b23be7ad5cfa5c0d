#include "lanegeo/core/estimate.hpp"

namespace lanegeo::core {

const char* toString(TrackingState state) {
  switch (state) {
    case TrackingState::Initializing: return "INITIALIZING";
    case TrackingState::Tracking: return "TRACKING";
    case TrackingState::Degraded: return "DEGRADED";
    case TrackingState::Lost: return "LOST";
  }
  return "UNKNOWN";
}

const char* toString(FrameStatus status) {
  switch (status) {
    case FrameStatus::Ok: return "ok";
    case FrameStatus::NoMap: return "no map";
    case FrameStatus::InvalidStamp: return "invalid stamp";
    case FrameStatus::OutOfOrder: return "out of order";
    case FrameStatus::InvalidPrior: return "invalid prior";
    case FrameStatus::NoDetections: return "no detections";
    case FrameStatus::OutsideMap: return "outside map";
    case FrameStatus::TooFewAssociations: return "too few associations";
    case FrameStatus::InternalError: return "internal error";
    case FrameStatus::SolveFailed: return "solve failed";
  }
  return "unknown";
}

}  // namespace lanegeo::core
