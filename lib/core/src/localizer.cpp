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
#include "step_clock.hpp"

namespace lanegeo::core {

using Clock = detail::StepClock;
using detail::msSince;

Localizer::Localizer(LocalizerConfig config, std::uint64_t seed)
    : config_(std::move(config)),
      seed_(seed),
      rng_(seed),
      graph_(config_.graph),
      history_(config_.history),
      machine_(config_.state),
      frames_since_attempt_(config_.reacquisition.period_frames) {
  validateConfig(config_);
}

void Localizer::setMap(std::shared_ptr<const LaneMap> map) { map_ = std::move(map); }

void Localizer::reset() {
  rng_.seed(seed_);
  corrections_.clear();
  graph_.clear();
  history_.clear();
  machine_.reset();
  has_last_ = false;
  jump_frames_ = 0;
  doubt_since_stamp_ = 0.0;
  warm_frames_left_ = 0;
  frames_since_attempt_ = config_.reacquisition.period_frames;  // first attempt at once
  reacquisition_note_.clear();
  has_initial_ = false;
  initial_placed_ = false;
}

Estimate Localizer::process(const Frame& frame) noexcept {
  Estimate e;
  process(frame, e);
  return e;
}

void Localizer::process(const Frame& frame, Estimate& e) noexcept {
  // A fresh Estimate that keeps the capacity of `e`'s reason and warnings (moved out and
  // back: pointers, no copy), so that a caller reusing one Estimate allocates nothing.
  std::string reason = std::move(e.reason);
  std::vector<std::string> warnings = std::move(e.warnings);
  e = Estimate{};
  reason.clear();
  warnings.clear();
  e.reason = std::move(reason);
  e.warnings = std::move(warnings);
  const auto t0 = Clock::now();
  try {
    e.stamp = frame.stamp;
    if (record_detail_) detail_.recorded = false;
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
}

bool Localizer::validate(const Frame& f, Estimate& e) const {
  e.pose = has_last_ ? last_estimate_ : f.prior;
  e.pose_valid = has_last_;
  e.state = machine_.state();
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
  if (has_last_ && priorStepM(f) > config_.input.max_prior_jump_m) {
    e.status = FrameStatus::InvalidPrior;
    e.reason = "frame skipped: prior jumped " +
               std::to_string(priorStepM(f)) +
               " m since the previous frame (input.max_prior_jump_m)";
    return false;
  }
  return true;
}

SearchArea Localizer::searchArea(double s) const {
  const SearchArea phi = config_.dcsac.maxArea();
  const TrackingState state = machine_.state();
  if (has_initial_ && state == TrackingState::Initializing) return initial_area_;  // a given start
  if (state == TrackingState::Lost) return phi.scaled(config_.state.lost_search_scale);
  if (state == TrackingState::Degraded || state == TrackingState::Initializing ||
      !config_.self_tuning.enabled)
    return phi;
  const SearchArea tuned = selfTunedSearchArea(phi, s, config_.self_tuning.s_min_per_m);  // Eq. 8
  // After a warm start the handover's drift is taken out by a re-acquisition (reacquireIfDue);
  // without one, the warm-start box. Not as a fallback when a re-acquisition could not run
  // (too few points): DC-SAC picks the along-track position anywhere in the box on a
  // straight road (2.2 m off on the fleet test's car6), NN at worst misses a frame.
  if (warm_frames_left_ == 0 || config_.reacquisition.enabled) return tuned;
  const SearchArea handover = phi.scaled(config_.state.warm_start_search_scale);
  return {std::max(tuned.x_m, handover.x_m), std::max(tuned.y_m, handover.y_m),
          std::max(tuned.yaw_rad, handover.yaw_rad)};
}

bool Localizer::priorJumpStayed(const Frame& f) {
  const double lim = config_.input.max_abs_coordinate_m;
  const bool jumped = has_last_ && f.prior.isFinite() && std::abs(f.prior.x) <= lim && std::abs(f.prior.y) <= lim &&
                      priorStepM(f) > config_.input.max_prior_jump_m;
  if (!jumped) {
    jump_frames_ = 0;
    return false;
  }
  const bool stays = jump_frames_ > 0 &&
                     (f.prior.translation() - jump_prior_.translation()).norm() <= config_.input.max_prior_jump_m;
  jump_frames_ = stays ? jump_frames_ + 1 : 1;
  jump_prior_ = f.prior;
  return jump_frames_ >= config_.input.prior_jump_restart_frames;
}

void Localizer::processFrame(const Frame& f, Estimate& e) {
  auto t = Clock::now();
  std::string restart_note;
  if (!validate(f, e)) {
    if (!priorJumpStayed(f)) return;  // skipped: nothing of the track changes
    restart_note = "prior jumped " + std::to_string(priorStepM(f)) +
                   " m and stayed for " + std::to_string(jump_frames_) + " frames: track restarted from the prior";
    reset();
    e = Estimate{};
    e.stamp = f.stamp;
    if (!validate(f, e)) return;
  }
  jump_frames_ = 0;
  e.frame_used = true;
  Step& s = beginStep();
  s.stamp = f.stamp;
  // 1 predict: x̄_i = x_{i-1} ⊕ Δx̂_{i-1,i}; the first frame starts from its prior.
  //   A given start (reinitialise): its pose, moved by the odometry since its instant.
  s.predicted = has_last_ ? last_estimate_.compose(last_prior_.between(f.prior)) : f.prior;
  if (has_initial_ && !initial_placed_) s.predicted = initial_.pose.compose(initial_.odometry.between(f.prior));
  // 2 DA-LMR of the detections (Eq. 6) and pseudo-entropy (Eq. 7)
  prepareDetections(f, e, s.det);
  e.counts.detection_points = s.det.points.size();
  const auto t_entropy = Clock::now();
  e.pseudo_entropy_per_m = pseudoEntropy(s.det.clean_polylines, config_.self_tuning.entropy,
                                         config_.input.max_points_per_polyline, scratch_.entropy);
  e.timings.entropy_ms = msSince(t_entropy);
  // Self-tuning factor of Eq. 8: how informative the scene is. It scales Φ only with
  // self-tuning (searchArea), but the state machine's test of an informative scene
  // (relocalisation, the search bound) uses it in every preset: like for like, a static-Φ
  // baseline does not move its window at every aliased jump on a straight road.
  const double info_factor = selfTuningFactor(e.pseudo_entropy_per_m, config_.self_tuning.s_min_per_m);
  s.informative = info_factor >= config_.relocalization.min_search_fraction &&
                  !config_.dcsac.maxArea().isZero();
  e.timings.preprocess_ms = msSince(t);
  // 3 re-acquisition while the track is in doubt
  reacquireIfDue(f, s, e);
  // 4 search area (Eq. 8 or static, widened by the state), local map, DC-SAC / NN; 5 landmarks
  e.search_area = searchArea(e.pseudo_entropy_per_m);
  if (warm_frames_left_ > 0) --warm_frames_left_;
  s.initial = s.predicted;
  if (record_detail_) detail_ = {true, f.stamp, s.predicted, e.search_area, {}};  // associations: associate()
  associate(s, e);
  // 6 the window: add the frame (predict-only frames keep the odometry chain), solve
  solveWindow(f, s, e);
  // 7 state machine and report
  report(s, e);
  if (!restart_note.empty()) e.reason = restart_note + "; " + e.reason;
}

void Localizer::report(const Step& s, Estimate& e) {
  const bool had_detections = !s.det.points.empty() && e.status != FrameStatus::NoMap;
  FrameQuality q = FrameQuality::Neutral;
  if (had_detections)
    q = e.status == FrameStatus::Ok && !e.predict_only && !s.at_bound ? FrameQuality::Good : FrameQuality::Bad;
  const TrackingState before = machine_.state();
  const TrackingState after = machine_.update(q, e.reacquired, config_.reacquisition.enabled);
  if (before == TrackingState::Tracking && after != TrackingState::Tracking) {
    doubt_since_stamp_ = e.stamp;
    frames_since_attempt_ = config_.reacquisition.period_frames;  // first attempt at once
  }
  e.state = after;
  // Built in e.reason itself (its capacity kept by process(frame, e)); the restart note of
  // processFrame goes in front afterwards.
  std::string& reason = e.reason;
  reason.clear();
  if (e.status == FrameStatus::Ok) {
    reason += "ok";
  } else {
    reason += toString(e.status);
    reason += ": predict-only";
  }
  if (e.relocalized) reason += "; relocalised (window moved by a confident DC-SAC jump)";
  if (e.reacquired || (after != TrackingState::Tracking && !reacquisition_note_.empty())) {
    reason += "; ";
    reason += reacquisition_note_;
  }
  if (after != TrackingState::Tracking) {
    reason += "; ";
    reason += machine_.describe();
  }
  if (before != after) {
    reason += "; state ";
    reason += toString(before);
    reason += " -> ";
    reason += toString(after);
  }
  if (e.reinitialised)
    reason += "; re-initialised around the given pose (search ±" + std::to_string(initial_area_.x_m) + " m, ±" +
              std::to_string(initial_area_.y_m) + " m, ±" + std::to_string(initial_area_.yaw_rad) + " rad)";
  else if (has_initial_ && after == TrackingState::Initializing)
    reason += "; started from a given pose";
  if (after != TrackingState::Initializing) has_initial_ = false;  // the normal rules from here
}

}  // namespace lanegeo::core
