#include "lanegeo/core/localizer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <string>
#include <utility>

#include "lanegeo/core/da_lmr.hpp"
#include "lanegeo/core/dc_sac.hpp"
#include "lanegeo/core/marking_ends.hpp"
#include "lanegeo/core/polyline.hpp"
#include "lanegeo/core/pseudo_entropy.hpp"

namespace lanegeo::core {

namespace {
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}
}  // namespace

struct Localizer::Detections {
  std::vector<DalmrPoint> points;       // vehicle frame
  std::vector<Polyline2> clean_polylines;
  std::vector<MarkingType> types;  // of clean_polylines (Unknown unless input.use_marking_type)
  double max_range_m = 0.0;
};

Localizer::Localizer(LocalizerConfig config, std::uint64_t seed)
    : config_(std::move(config)), seed_(seed), rng_(seed), graph_(config_.graph) {
  validateConfig(config_);
}

void Localizer::setMap(std::shared_ptr<const LaneMap> map) { map_ = std::move(map); }

void Localizer::reset() {
  rng_.seed(seed_);
  corrections_.clear();
  graph_.clear();
  has_last_ = false;
  state_ = TrackingState::Initializing;
  good_total_ = bad_run_ = good_run_ = 0;
}

Estimate Localizer::process(const Frame& frame) noexcept {
  Estimate e;
  const auto t0 = Clock::now();
  try {
    e.stamp = frame.stamp;
    processFrame(frame, e);
  } catch (const std::exception& ex) {
    reset();
    e = Estimate{};
    e.stamp = frame.stamp;
    e.status = FrameStatus::InternalError;
    e.reason = std::string("internal error, track reset: ") + ex.what();
  } catch (...) {
    reset();
    e = Estimate{};
    e.stamp = frame.stamp;
    e.status = FrameStatus::InternalError;
    e.reason = "internal error, track reset";
  }
  e.timings.total_ms = msSince(t0);
  return e;
}

bool Localizer::validate(const Frame& f, Estimate& e) const {
  e.pose = has_last_ ? last_estimate_ : f.prior;
  e.pose_valid = has_last_;
  e.state = state_;
  e.covariance = graph_.size() > 0 ? graph_.newestCovariance() : Eigen::Matrix3d::Identity();
  if (!std::isfinite(f.stamp)) {
    e.status = FrameStatus::InvalidStamp;
    e.reason = "frame skipped: stamp is not finite";
    return false;
  }
  if (has_last_ && !(f.stamp > last_stamp_)) {
    e.status = FrameStatus::OutOfOrder;
    e.reason = "frame skipped: stamp " + std::to_string(f.stamp) +
               " s is not after the previous frame's " + std::to_string(last_stamp_) + " s";
    return false;
  }
  const double lim = config_.input.max_abs_coordinate_m;
  if (!f.prior.isFinite() || std::abs(f.prior.x) > lim || std::abs(f.prior.y) > lim) {
    e.status = FrameStatus::InvalidPrior;
    e.reason = "frame skipped: prior pose is not finite or beyond input.max_abs_coordinate_m";
    return false;
  }
  if (has_last_ && (f.prior.translation() - last_prior_.translation()).norm() > config_.input.max_prior_jump_m) {
    e.status = FrameStatus::InvalidPrior;
    e.reason = "frame skipped: prior jumped " +
               std::to_string((f.prior.translation() - last_prior_.translation()).norm()) +
               " m since the previous frame (input.max_prior_jump_m)";
    return false;
  }
  return true;
}

Localizer::Detections Localizer::prepareDetections(const Frame& f, Estimate& e) const {
  const InputConfig& in = config_.input;
  const DalmrConfig dalmr = map_ ? map_->config().dalmr : config_.map.dalmr;
  Detections d;
  const double range2 = in.max_detection_range_m * in.max_detection_range_m;
  for (std::size_t h = 0; h < f.markings.size(); ++h) {
    if (h >= in.max_polylines_per_frame || d.points.size() >= in.max_points_per_frame) {
      e.counts.dropped_polylines += f.markings.size() - h;
      e.warnings.push_back("detection cap hit: " + std::to_string(f.markings.size() - h) +
                           " polylines ignored (input.max_polylines_per_frame / max_points_per_frame)");
      break;
    }
    Polyline2 in_range;
    for (const Eigen::Vector2d& p : f.markings[h].points) {
      if (p.allFinite() && p.squaredNorm() <= range2) in_range.push_back(p);
      else ++e.counts.dropped_points;
    }
    CleanedPolyline clean = cleanPolyline(in_range, in.min_segment_m);
    e.counts.dropped_points += clean.dropped_duplicates;
    if (clean.points.size() < 2) {
      ++e.counts.dropped_polylines;
      continue;
    }
    const std::size_t room = std::min(in.max_points_per_polyline, in.max_points_per_frame - d.points.size());
    const MarkingType type = in.use_marking_type ? f.markings[h].type : MarkingType::Unknown;
    std::vector<DalmrPoint> pts =
        dalmrPoints(clean.points, static_cast<std::uint32_t>(d.clean_polylines.size()), dalmr, room, type);
    for (const DalmrPoint& p : pts) d.max_range_m = std::max(d.max_range_m, p.position.norm());
    d.points.insert(d.points.end(), pts.begin(), pts.end());
    d.clean_polylines.push_back(std::move(clean.points));
    d.types.push_back(type);
  }
  if (e.counts.dropped_points > 0)
    e.warnings.push_back(std::to_string(e.counts.dropped_points) +
                         " detection points dropped (non-finite, duplicate or out of range)");
  return d;
}

SearchArea Localizer::searchArea(double s) const {
  const SearchArea phi = config_.dcsac.maxArea();
  if (state_ == TrackingState::Lost) return phi.scaled(config_.state.lost_search_scale);
  if (state_ == TrackingState::Degraded || state_ == TrackingState::Initializing ||
      !config_.self_tuning.enabled)
    return phi;
  return selfTunedSearchArea(phi, s, config_.self_tuning.s_min_per_m);  // Eq. 8
}

void Localizer::processFrame(const Frame& f, Estimate& e) {
  auto t = Clock::now();
  if (!validate(f, e)) return;  // skipped: nothing of the track changes
  e.frame_used = true;
  // 1 predict: x̄_i = x_{i-1} ⊕ Δx̂_{i-1,i}; the first frame starts from its prior.
  const Pose2 predicted = has_last_ ? last_estimate_.compose(last_prior_.between(f.prior)) : f.prior;
  // 2 DA-LMR of the detections (Eq. 6) and pseudo-entropy (Eq. 7)
  const Detections det = prepareDetections(f, e);
  e.counts.detection_points = det.points.size();
  e.pseudo_entropy_per_m = pseudoEntropy(det.clean_polylines, config_.self_tuning.entropy,
                                         config_.input.max_points_per_polyline);
  // 3 search area (Eq. 8 or static), widened by the state machine
  e.search_area = searchArea(e.pseudo_entropy_per_m);
  e.timings.preprocess_ms = msSince(t);
  t = Clock::now();
  Pose2 initial = predicted;
  std::vector<GraphLandmark> landmarks;
  const double tau = config_.dcsac.inlier_threshold_m;
  bool at_bound = false;
  // Self-tuning factor of Eq. 8 (1 for the static baselines): how informative the scene is.
  const double info_factor = config_.self_tuning.enabled
                                 ? selfTuningFactor(e.pseudo_entropy_per_m, config_.self_tuning.s_min_per_m)
                                 : 1.0;
  const bool informative = info_factor >= config_.relocalization.min_search_fraction &&
                           !config_.dcsac.maxArea().isZero();
  if (!map_ || map_->empty()) {
    e.status = FrameStatus::NoMap;
  } else if (det.points.empty()) {
    e.status = FrameStatus::NoDetections;
  } else {
    // 4 local map around x̄ (one k-d tree query) and DC-SAC / NN
    const SearchArea& a = e.search_area;
    const double radius = std::min(config_.input.local_map_max_radius_m,
                                   det.max_range_m * (1.0 + a.yaw_rad) + std::hypot(a.x_m, a.y_m) + tau + 1.0);
    local_map_.build(*map_, predicted.translation(), radius,
                     std::max(1.0, tau + 0.5 * map_->config().dalmr.resample_step_m));
    e.counts.local_map_points = local_map_.size();
    if (local_map_.empty()) {
      e.status = FrameStatus::OutsideMap;
    } else {
      const DcSacResult r = runDcSac(det.points, local_map_, predicted, a, config_.dcsac, rng_);
      e.correction = r.correction;
      e.dcsac_score = r.score;
      e.counts.associations = e.counts.inliers = r.inliers;
      e.counts.hypotheses = r.hypotheses_tried;
      at_bound = r.at_search_bound && informative;
      if (r.inliers < config_.state.min_inliers) {
        e.status = FrameStatus::TooFewAssociations;
      } else {
        e.timings.association_ms = msSince(t);
        t = Clock::now();
        initial = predicted.compose(r.correction);
        // 5 covariance: Σ_i = Ψ(ΔT window) (Eq. 9), Σ_ik = J Σ_i Jᵀ (Eqs. 11-12), world frame
        Eigen::Matrix3d sigma_i = Eigen::Matrix3d::Identity();
        if (config_.covariance.enabled) {
          corrections_.push(r.correction, config_.covariance.window_frames);
          sigma_i = corrections_.covariance(config_.covariance);
        }
        const double fs = config_.covariance.fixed_sigma_m;
        const auto covarianceOf = [&](const Eigen::Vector2d& d) -> Eigen::Matrix2d {
          if (!config_.covariance.enabled) return fs * fs * Eigen::Matrix2d::Identity();
          return worldLandmarkCovariance(predicted.yaw, r.correction, d, sigma_i,  // R(θ̄) J Σ Jᵀ R(θ̄)ᵀ
                                         config_.covariance.detection_sigma_m);
        };
        const std::size_t n = r.associations.size();
        const std::size_t keep = std::min(n, config_.graph.max_landmarks_per_frame);
        for (std::size_t k = 0; k < keep; ++k) {  // uniform stride over the associations
          const Association& as = r.associations[k * n / keep];
          GraphLandmark lm;
          lm.detection = det.points[as.detection].position;
          lm.landmark = as.landmark;
          lm.normal = as.normal;
          lm.covariance = covarianceOf(lm.detection);
          landmarks.push_back(lm);
        }
        // Marking ends matched at the DC-SAC pose: point-to-point (marking_ends.hpp)
        const std::vector<MarkingEnd> ends = detectedEnds(det.clean_polylines, det.types, config_.ends);
        for (const EndMatch& m : matchEnds(ends, initial, *map_, config_.ends)) {
          GraphLandmark lm;
          lm.detection = m.detection;
          lm.landmark = m.landmark;
          lm.covariance = covarianceOf(m.detection);
          lm.point_to_point = true;
          landmarks.push_back(lm);
          ++e.counts.end_landmarks;
        }
        e.counts.landmarks = landmarks.size();
        e.timings.covariance_ms = msSince(t);
        t = Clock::now();
        // 6a relocalisation: a confident jump moves the whole window (rule in the header)
        const RelocalizationConfig& rl = config_.relocalization;
        const bool jump = r.correction.translation().norm() > rl.jump_translation_m ||
                          std::abs(r.correction.yaw) > rl.jump_yaw_rad;
        const bool confident = static_cast<double>(r.inliers) >=
                               rl.min_inlier_ratio * static_cast<double>(det.points.size());
        if (rl.enabled && informative && jump && confident && graph_.size() > 0) {
          graph_.applyCorrection(initial.compose(predicted.inverse()));
          e.relocalized = true;
        }
      }
    }
  }
  if (e.timings.association_ms == 0.0) e.timings.association_ms = msSince(t);
  t = Clock::now();
  // 6b add the frame to the window graph (predict-only frames keep the odometry chain)
  e.predict_only = landmarks.empty();
  graph_.addFrame(f.stamp, f.prior, initial, std::move(landmarks));
  const GraphSolveSummary gs = graph_.solve();
  e.solver_iterations = gs.iterations;
  e.pose = graph_.newestPose();
  e.covariance = graph_.newestCovariance();
  e.pose_valid = true;
  e.timings.graph_ms = msSince(t);
  has_last_ = true;
  last_stamp_ = f.stamp;
  last_prior_ = f.prior;
  last_estimate_ = e.pose;
  // 7 state machine
  const bool had_detections = !det.points.empty() && e.status != FrameStatus::NoMap;
  const bool good = e.status == FrameStatus::Ok && !e.predict_only && !at_bound;
  updateState(e, had_detections, good);
}

void Localizer::updateState(Estimate& e, bool had_detections, bool good) {
  const StateConfig& s = config_.state;
  if (had_detections) {
    if (good) {
      ++good_total_;
      ++good_run_;
      bad_run_ = 0;
    } else {
      ++bad_run_;
      good_run_ = 0;
    }
  }
  const TrackingState before = state_;
  if (bad_run_ >= s.lost_after_frames) state_ = TrackingState::Lost;
  else if (bad_run_ >= s.degrade_after_frames && state_ != TrackingState::Lost) state_ = TrackingState::Degraded;
  else if ((state_ == TrackingState::Degraded || state_ == TrackingState::Lost) && good_run_ >= s.recover_after_frames)
    state_ = TrackingState::Tracking;
  else if (state_ == TrackingState::Initializing && good_total_ >= s.init_frames)
    state_ = TrackingState::Tracking;
  e.state = state_;
  std::string reason = e.status == FrameStatus::Ok ? "ok" : std::string(toString(e.status)) + ": predict-only";
  if (e.relocalized) reason += "; relocalised (window moved by a confident DC-SAC jump)";
  if (state_ == TrackingState::Degraded)
    reason += "; DEGRADED after " + std::to_string(bad_run_) + " bad frames (too few inliers, no map or ΔT* at the search bound): full search area";
  if (state_ == TrackingState::Lost)
    reason += "; LOST after " + std::to_string(bad_run_) + " bad frames: widened search area";
  if (before != state_) reason += std::string("; state ") + toString(before) + " -> " + toString(state_);
  e.reason = reason;
}

}  // namespace lanegeo::core
