#include "lanegeo/core/detection_history.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace lanegeo::core {

void validateDetectionHistoryConfig(const DetectionHistoryConfig& c) {
  const auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("LocalizerConfig: history." + what);
  };
  require(std::isfinite(c.window_s) && c.window_s > 0.0, "window_s must be > 0");
  require(std::isfinite(c.max_travel_m) && c.max_travel_m > 0.0, "max_travel_m must be > 0");
  require(c.max_frames >= 1, "max_frames must be >= 1");
  require(c.points_per_frame >= 1, "points_per_frame must be >= 1");
  require(c.max_submap_points >= 2, "max_submap_points must be >= 2");
  require(std::isfinite(c.max_prior_step_m) && c.max_prior_step_m > 0.0, "max_prior_step_m must be > 0");
  require(std::isfinite(c.max_prior_step_yaw_rad) && c.max_prior_step_yaw_rad > 0.0,
          "max_prior_step_yaw_rad must be > 0");
}

bool DetectionHistory::isPriorJump(const Pose2& prior) const {
  if (frames_.empty()) return false;
  const Pose2 step = frames_.back().prior.between(prior);
  return step.translation().norm() > config_.max_prior_step_m ||
         std::abs(step.yaw) > config_.max_prior_step_yaw_rad;
}

void DetectionHistory::push(double stamp, const Pose2& prior, const Pose2& estimate,
                            const std::vector<DalmrPoint>& points) {
  if (isPriorJump(prior)) frames_.clear();
  frames_.reserve(config_.max_frames + 1);
  Entry& e = frames_.pushSlot();  // a reused slot: its points keep their capacity
  e.stamp = stamp;
  e.prior = prior;
  e.estimate = estimate;
  const std::size_t n = points.size();
  const std::size_t keep = std::min(n, config_.points_per_frame);
  e.points.clear();
  for (std::size_t k = 0; k < keep; ++k) e.points.push_back(points[k * n / keep]);
  while (frames_.size() > config_.max_frames ||
         (frames_.size() > 1 && stamp - frames_.front().stamp > config_.window_s))
    frames_.popFront();
  double travel = travelM();  // each pass drops the oldest segment of the track
  while (frames_.size() > 1 && travel > config_.max_travel_m) {
    travel -= (frames_[1].estimate.translation() - frames_[0].estimate.translation()).norm();
    frames_.popFront();
  }
}

double DetectionHistory::travelM() const {
  double d = 0.0;
  for (std::size_t k = 1; k < frames_.size(); ++k)
    d += (frames_[k].estimate.translation() - frames_[k - 1].estimate.translation()).norm();
  return d;
}

std::size_t DetectionHistory::points() const {
  std::size_t n = 0;
  for (const Entry& e : frames_) n += e.points.size();
  return n;
}

std::vector<DalmrPoint> DetectionHistory::stacked(const Pose2& current, std::size_t max_points) const {
  std::vector<DalmrPoint> out;
  appendStacked(current, max_points, out);
  return out;
}

void DetectionHistory::appendStacked(const Pose2& current, std::size_t max_points,
                                     std::vector<DalmrPoint>& out) const {
  const Pose2 inv = current.inverse();
  std::size_t added = 0;
  for (std::size_t k = frames_.size(); k-- > 0;) {  // newest first
    const Entry& entry = frames_[k];
    const Pose2 rel = inv.compose(entry.estimate);  // frame k -> current vehicle frame
    const Eigen::Matrix2d r = rel.rotation();
    for (const DalmrPoint& p : entry.points) {
      if (added >= max_points) return;
      DalmrPoint q = p;
      q.position = rel.transform(p.position);
      q.tangent = r * p.tangent;
      out.push_back(q);
      ++added;
    }
  }
}

void DetectionHistory::applyCorrection(const Pose2& correction) {
  for (Entry& e : frames_) e.estimate = correction.compose(e.estimate);
}

}  // namespace lanegeo::core
