// Steps 3-6 of Localizer::process (see localizer.hpp): re-acquisition, association,
// landmarks, relocalisation and the window solve.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include "lanegeo/core/localizer.hpp"
#include "step_clock.hpp"
#include "lanegeo/core/marking_ends.hpp"
#include "lanegeo/core/reacquisition.hpp"

namespace lanegeo::core {

using Clock = detail::StepClock;
using detail::msSince;

void Localizer::moveTrack(const Pose2& world_correction) {
  if (graph_.size() > 0) graph_.applyCorrection(world_correction);
  history_.applyCorrection(world_correction);
}

void Localizer::reacquireIfDue(const Frame& f, Step& s, Estimate& e) {
  const ReacquisitionConfig& rc = config_.reacquisition;
  ++frames_since_attempt_;
  // The first state.warm_start_frames after a warm start (still TRACKING) try one each,
  // over the handover's drift (Φ · warm_start_search_scale): where the along-track position
  // is ambiguous a re-acquisition keeps it (DC-SAC in a box would pick it anywhere in the
  // box). Accepted, the attempts end; either way the frame searches the self-tuned area.
  const bool handover = warm_frames_left_ > 0;
  if (!rc.enabled || !map_ || map_->empty() || (machine_.state() == TrackingState::Tracking && !handover)) return;
  if (history_.isPriorJump(f.prior)) history_.clear();  // the stack would mix two worlds
  if (!handover && (frames_since_attempt_ < rc.period_frames || history_.frames() + 1 < rc.min_frames)) return;
  // The submap: this frame's points, then the history's, in the frame of x̄.
  std::vector<DalmrPoint> stack = s.det.points;
  const std::vector<DalmrPoint> older = history_.stacked(s.predicted, 4 * rc.max_points);
  stack.insert(stack.end(), older.begin(), older.end());
  if (stack.size() < rc.min_points) return;
  frames_since_attempt_ = 0;
  // E: the prior's uncertainty at the start; else growing with the time in doubt.
  const double in_doubt_s = std::max(0.0, f.stamp - doubt_since_stamp_);
  const SearchArea box = config_.dcsac.maxArea().scaled(config_.state.warm_start_search_scale);
  double extent = handover ? std::max(box.x_m, box.y_m)
                  : machine_.state() == TrackingState::Initializing
                      ? rc.max_extent_m
                      : std::min(rc.max_extent_m, rc.initial_extent_m + rc.growth_m_per_s * in_doubt_s);
  ReacquisitionConfig scan = rc;
  if (has_initial_ && machine_.state() == TrackingState::Initializing) {  // a given start: its area
    extent = std::max(initial_area_.x_m, initial_area_.y_m);
    scan.yaw_extent_rad = initial_area_.yaw_rad;
  }
  const auto t = Clock::now();
  const ReacquisitionResult r = reacquire(stack, *map_, s.predicted, extent, scan, field_);
  e.timings.reacquisition_ms = msSince(t);
  e.counts.reacquisition_hypotheses = r.hypotheses;
  reacquisition_note_ = "re-acquisition over " + std::to_string(r.points) + " points, ±" +
                        std::to_string(static_cast<int>(std::lround(extent))) + " m: " + r.reason;
  if (!r.accepted) return;
  const Pose2 moved = s.predicted.compose(r.correction);
  moveTrack(moved.compose(s.predicted.inverse()));
  s.predicted = moved;
  if (handover) {
    warm_frames_left_ = 0;  // the handover's drift is taken out: the self-tuned area again
  } else {
    corrections_.clear();  // the Ψ window's corrections were made around the old track
  }
  e.reacquired = true;
}

void Localizer::associate(Step& s, Estimate& e) {
  auto t = Clock::now();
  const Detections& det = s.det;
  const double tau = config_.dcsac.inlier_threshold_m;
  if (!map_ || map_->empty()) {
    e.status = FrameStatus::NoMap;
    return;
  }
  if (det.points.empty()) {
    e.status = FrameStatus::NoDetections;
    return;
  }
  // Multi-frame association: a sparse frame searches with the stacked submap.
  const DetectionHistoryConfig& hc = config_.history;
  std::vector<DalmrPoint>& submap = scratch_.submap;  // capacity kept between frames
  submap.clear();
  if (hc.multi_frame_association && det.points.size() < hc.sparse_below_points && history_.frames() > 0) {
    submap.assign(det.points.begin(), det.points.end());
    history_.appendStacked(s.predicted, hc.max_submap_points, submap);
    submap.resize(std::min(submap.size(), hc.max_submap_points));
    e.counts.submap_points = submap.size();
  }
  const std::vector<DalmrPoint>& search_points = submap.empty() ? det.points : submap;
  double max_range = det.max_range_m;
  for (const DalmrPoint& p : search_points) max_range = std::max(max_range, p.position.norm());
  const SearchArea& a = e.search_area;
  const double radius = std::min(config_.input.local_map_max_radius_m,
                                 max_range * (1.0 + a.yaw_rad) + std::hypot(a.x_m, a.y_m) + tau + 1.0);
  const auto t_local = Clock::now();
  local_map_.build(*map_, s.predicted.translation(), radius,
                   std::max(1.0, tau + 0.5 * map_->config().dalmr.resample_step_m));
  e.timings.local_map_ms = msSince(t_local);
  e.counts.local_map_points = local_map_.size();
  if (local_map_.empty()) {
    e.status = FrameStatus::OutsideMap;
    e.timings.association_ms = msSince(t);
    return;
  }
  DcSacResult& r = scratch_.dcsac;  // its associations' capacity kept between frames
  runDcSac(search_points, local_map_, s.predicted, a, config_.dcsac, rng_, dcsac_workspace_, r);
  e.timings.dcsac_search_ms = r.search_ms;
  e.timings.dcsac_refit_ms = r.refit_ms;
  if (!submap.empty()) {  // the frame's own points under the submap's ΔT*
    double score = 1.0;
    associateNearest(det.points, local_map_, s.predicted.compose(r.correction), tau, &score,
                     associationMinAbsCos(config_.dcsac), r.associations);
    r.inliers = r.associations.size();
  }
  e.correction = r.correction;
  e.dcsac_score = r.score;
  e.counts.associations = e.counts.inliers = r.inliers;
  e.counts.hypotheses = r.hypotheses_tried;
  s.at_bound = r.at_search_bound && s.informative;
  if (record_detail_)
    for (const Association& as : r.associations)
      detail_.associations.push_back({det.points[as.detection].position, as.landmark});
  e.timings.association_ms = msSince(t);
  if (!enoughAssociations(r.inliers, det.points.size(), config_.state)) {
    e.status = FrameStatus::TooFewAssociations;
    return;
  }
  t = Clock::now();
  s.initial = s.predicted.compose(r.correction);
  addLandmarks(r, s, e);
  e.timings.covariance_ms = msSince(t);
  relocalizeIfConfident(r, s, e);
}

void Localizer::addLandmarks(const DcSacResult& r, Step& s, Estimate& e) {
  // Σ_i = Ψ(ΔT window) (Eq. 9); Σ_ik = J Σ_i Jᵀ (Eqs. 11-12) in the frame of x̄ (where ΔT
  // and J live), rotated to the world by R(θ̄).
  Eigen::Matrix3d sigma_i = Eigen::Matrix3d::Identity();
  if (config_.covariance.enabled) {
    corrections_.push(r.correction, config_.covariance.window_frames);
    sigma_i = corrections_.covariance(config_.covariance);
  }
  const double fs = config_.covariance.fixed_sigma_m;
  const auto covarianceOf = [&](const Eigen::Vector2d& d) -> Eigen::Matrix2d {
    if (!config_.covariance.enabled) return fs * fs * Eigen::Matrix2d::Identity();
    return worldLandmarkCovariance(s.predicted.yaw, r.correction, d, sigma_i,  // R(θ̄) J Σ Jᵀ R(θ̄)ᵀ
                                   config_.covariance.detection_sigma_m);
  };
  const std::size_t n = r.associations.size();
  const std::size_t keep = std::min(n, config_.graph.max_landmarks_per_frame);
  const auto kept = [&](std::size_t k) -> const Association& { return r.associations[k * n / keep]; };
  for (std::size_t k = 0; k < keep; ++k) {  // uniform stride over the associations
    const Association& as = kept(k);
    GraphLandmark lm;
    lm.detection = s.det.points[as.detection].position;
    lm.landmark = as.landmark;
    lm.normal = as.normal;
    lm.covariance = covarianceOf(lm.detection);
    lm.map_marking = map_->points()[as.map_point].polyline;
    s.landmarks.push_back(lm);
  }
  addLineMapError(s);
  // Marking ends matched at the DC-SAC pose: point-to-point (marking_ends.hpp)
  Scratch& sc = scratch_;
  detectedEnds(s.det.clean_polylines, s.det.types, config_.ends, sc.ends, sc.detected_ends);
  matchEnds(sc.detected_ends, s.initial, *map_, config_.ends, sc.ends, sc.end_matches);
  for (const EndMatch& m : sc.end_matches) {
    GraphLandmark lm;
    lm.detection = m.detection;
    lm.landmark = m.landmark;
    lm.covariance = covarianceOf(m.detection);
    lm.map_offset_sigma_m = config_.ends.position_sigma_m;
    lm.point_to_point = true;
    s.landmarks.push_back(lm);
    ++e.counts.end_landmarks;
  }
  e.counts.landmarks = s.landmarks.size();
}

void Localizer::relocalizeIfConfident(const DcSacResult& r, Step& s, Estimate& e) {
  const RelocalizationConfig& rl = config_.relocalization;
  const bool jump = r.correction.translation().norm() > rl.jump_translation_m ||
                    std::abs(r.correction.yaw) > rl.jump_yaw_rad;
  const bool confident = static_cast<double>(r.inliers) >=
                         rl.min_inlier_ratio * static_cast<double>(s.det.points.size());
  if (rl.enabled && s.informative && jump && confident && graph_.size() > 0 && historyConfirms(s.initial, s)) {
    moveTrack(s.initial.compose(s.predicted.inverse()));
    e.relocalized = true;
  }
}

void Localizer::addLineMapError(Step& s) {
  // A short marking (at most max_dash_length_m: a dash, placed by its two clicked ends) is
  // drawn off by one offset for all its points; a long line is drawn along its length.
  const double sigma = config_.covariance.map_line_sigma_m;
  if (!(sigma > 0.0)) return;
  const double short_points = map_->config().max_dash_length_m / map_->config().dalmr.resample_step_m;
  for (GraphLandmark& lm : s.landmarks) {
    const MapMarkingInfo& info = map_->markings()[lm.map_marking];
    if (static_cast<double>(info.point_count) <= short_points) lm.map_offset_sigma_m = sigma;
  }
}

bool Localizer::historyConfirms(const Pose2& jumped, const Step& s) {
  const RelocalizationConfig& rl = config_.relocalization;
  if (rl.min_history_points == 0) return true;  // no test
  std::vector<DalmrPoint>& older = scratch_.jump_check;  // capacity kept between frames
  older.clear();
  history_.appendStacked(s.predicted, config_.history.max_submap_points, older);
  if (older.size() < rl.min_history_points) return true;
  const double tau = config_.dcsac.inlier_threshold_m, cos_min = associationMinAbsCos(config_.dcsac);
  double stay = 1.0, moved = 1.0;
  associateNearest(older, local_map_, s.predicted, tau, &stay, cos_min, scratch_.jump_associations);
  associateNearest(older, local_map_, jumped, tau, &moved, cos_min, scratch_.jump_associations);
  return moved < stay;
}

void Localizer::solveWindow(const Frame& f, Step& s, Estimate& e) {
  const auto t = Clock::now();
  e.predict_only = s.landmarks.empty();
  graph_.addFrame(f.stamp, f.prior, s.initial, s.landmarks);
  if (has_initial_ && !initial_placed_) {  // a given start: the gauge at its pose and covariance
    graph_.setGaugePrior(s.predicted, initial_.covariance);
    initial_placed_ = true;
    e.reinitialised = true;
  }
  const GraphSolveSummary gs = graph_.solve();
  e.timings.solve_ms = gs.solve_ms;
  e.timings.window_covariance_ms = gs.covariance_ms;
  e.solver_iterations = gs.iterations;
  e.pose = graph_.newestPose();
  e.covariance = graph_.newestCovariance();
  e.pose_valid = gs.usable && e.pose.isFinite() && e.covariance.allFinite();
  if (!e.pose_valid) {
    // Not published as a valid pose; the track goes on from the prediction.
    e.status = FrameStatus::SolveFailed;
    e.pose = s.initial;
    s.solve_failed = true;
  }
  e.timings.graph_ms = msSince(t);
  has_last_ = true;
  last_stamp_ = f.stamp;
  last_prior_ = f.prior;
  last_estimate_ = e.pose;
  history_.push(f.stamp, f.prior, e.pose, s.det.points);
}

}  // namespace lanegeo::core
