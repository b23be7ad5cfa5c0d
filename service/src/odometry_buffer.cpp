#include "lanegeo/service/odometry_buffer.hpp"

#include <algorithm>

#include "lanegeo/core/prior_interpolation.hpp"

namespace lanegeo::service {

const char* toString(PriorStatus status) {
  switch (status) {
    case PriorStatus::Ok: return "ok";
    case PriorStatus::NotCovered: return "odometry_not_covered";
    case PriorStatus::TooOld: return "odometry_too_old";
    case PriorStatus::Gap: return "odometry_gap";
    case PriorStatus::Empty: return "no_odometry";
  }
  return "unknown";
}

OdometryPush OdometryBuffer::push(const core::StampedPose& pose) {
  if (!std::isfinite(pose.stamp) || !pose.pose.isFinite()) return OdometryPush::NonFinite;
  std::lock_guard<std::mutex> lock(mutex_);
  if (!poses_.empty() && pose.stamp <= poses_.back().stamp) {
    const bool far_back = config_.clock_jump_s > 0.0 && pose.stamp < poses_.back().stamp - config_.clock_jump_s;
    if (!far_back) return OdometryPush::OutOfOrder;
    if (!jump_run_.empty() && pose.stamp <= jump_run_.back().stamp) jump_run_.clear();
    jump_run_.push_back(pose);
    if (jump_run_.size() < config_.clock_jump_samples) return OdometryPush::OutOfOrder;
    poses_.swap(jump_run_);
    jump_run_.clear();
    return OdometryPush::ClockJumpBack;
  }
  jump_run_.clear();
  poses_.push_back(pose);
  while (poses_.size() > config_.buffer_size) poses_.pop_front();
  return OdometryPush::Accepted;
}

Prior OdometryBuffer::priorAt(double stamp) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (poses_.empty()) return {PriorStatus::Empty, {}};
  const auto& newest = poses_.back();
  if (stamp > newest.stamp) {
    if (stamp - newest.stamp <= config_.max_extrapolation_s) return {PriorStatus::Ok, newest.pose};
    return {PriorStatus::NotCovered, {}};
  }
  if (stamp < poses_.front().stamp) {
    // Before the oldest pose kept: held within the extrapolation margin, as the offline
    // runner does (core::interpolatePose), so replay and `lanegeo run` agree.
    if (poses_.front().stamp - stamp <= config_.max_extrapolation_s) {
      return {PriorStatus::Ok, poses_.front().pose};
    }
    return {PriorStatus::TooOld, {}};
  }
  const auto after = std::lower_bound(
      poses_.begin(), poses_.end(), stamp,
      [](const core::StampedPose& p, double t) { return p.stamp < t; });
  if (after->stamp == stamp) return {PriorStatus::Ok, after->pose};
  const auto before = std::prev(after);
  if (after->stamp - before->stamp > config_.max_gap_s) return {PriorStatus::Gap, {}};
  return {PriorStatus::Ok, core::interpolateBetween(*before, *after, stamp)};
}

std::optional<double> OdometryBuffer::newestStamp() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (poses_.empty()) return std::nullopt;
  return poses_.back().stamp;
}

bool OdometryBuffer::worthWaiting(double stamp) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return !poses_.empty() && stamp - poses_.back().stamp <= config_.max_gap_s;
}

std::size_t OdometryBuffer::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return poses_.size();
}

}  // namespace lanegeo::service
