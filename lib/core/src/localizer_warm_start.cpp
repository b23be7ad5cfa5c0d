// Localizer::snapshot and Localizer::warmStart: a track handed from one Localizer to
// another (the fleet's shards), see track_snapshot.hpp; Localizer::reinitialise: a track
// started from a given pose (initial_pose.hpp).
#include <cmath>

#include "lanegeo/core/localizer.hpp"

namespace lanegeo::core {

std::string trackSnapshotProblem(const TrackSnapshot& s) {
  if (!s.valid) return "snapshot holds no track (no frame was used)";
  if (!std::isfinite(s.stamp)) return "stamp is not finite";
  if (!s.pose.isFinite()) return "pose is not finite";
  if (!s.odometry.isFinite()) return "odometry pose is not finite";
  if (!s.covariance.allFinite()) return "covariance is not finite";
  for (int k = 0; k < 3; ++k)
    if (!(s.covariance(k, k) > 0.0)) return "covariance diagonal is not positive";
  const auto state = static_cast<std::uint8_t>(s.state);
  if (state > static_cast<std::uint8_t>(TrackingState::Lost)) return "tracking state is out of range";
  for (const Pose2& c : s.corrections)
    if (!c.isFinite()) return "a correction of the Psi window is not finite";
  return "";
}

TrackSnapshot Localizer::snapshot() const {
  TrackSnapshot s;
  s.valid = has_last_;
  s.stamp = last_stamp_;
  s.pose = last_estimate_;
  s.odometry = last_prior_;
  s.covariance = graph_.size() > 0 ? graph_.newestCovariance() : Eigen::Matrix3d::Identity();
  s.state = machine_.state();
  s.corrections.clear();
  for (const Pose2& c : corrections_.corrections()) s.corrections.push_back(c);
  return s;
}

bool Localizer::warmStart(const TrackSnapshot& s) {
  reset();
  if (!trackSnapshotProblem(s).empty()) return false;
  // 1 the window: one frame at the snapshot's stamp and odometry pose, without landmarks
  //   (they were associated by the other Localizer). The window's gauge prior sits at the
  //   first frame's odometry pose; the world correction pose ⊕ odometry⁻¹ moves that frame
  //   and the gauge prior onto the snapshot's pose, so the next frames are anchored at the
  //   track, not at the biased odometry (which is what a cold start would do). The prior
  //   keeps the cold start's information (graph.initial_sigma_*): the window has no
  //   landmark information of its own yet either.
  graph_.addFrame(s.stamp, s.odometry, s.odometry, {});
  graph_.applyCorrection(s.pose.compose(s.odometry.inverse()));
  graph_.solve();
  // 2 the Ψ window (Eq. 9): the landmarks of the next frames get the track's spread at once
  for (const Pose2& c : s.corrections) corrections_.push(c, config_.covariance.window_frames);
  // 3 the state: as it was. A TRACKING track stays TRACKING: the handover was blind for a
  //   lease and up to a snapshot period, over which the odometry's bias moves by decimetres
  //   (a Gauss-Markov bias of σ 2.5 m, τ 90 s: σ·√(2·2 s/90 s) ≈ 0.5 m in 2 s; a heading
  //   bias turns the dead-reckoned ~20 m), more than nearest-neighbour association (τ) takes
  //   but much less than a dash period: its first state.warm_start_frames re-acquire over
  //   Φ · warm_start_search_scale (reacquireIfDue). DEGRADED's full Φ would hand DC-SAC the
  //   aliases of a dashed road that the track had ruled out (4.3 m along on the fleet test's
  //   car3). If the drift is larger still, the frames turn bad and the normal rules degrade
  //   the track. DEGRADED and LOST resume as they were (the bad frames that lead there are
  //   applied to the state machine, bounded by the state config); INITIALIZING stays
  //   (re-acquisition confirms the pose).
  if (s.state != TrackingState::Initializing) {
    machine_.update(FrameQuality::Good, true, config_.reacquisition.enabled);
    const std::size_t bad = s.state == TrackingState::Lost       ? config_.state.lost_after_frames
                            : s.state == TrackingState::Degraded ? config_.state.degrade_after_frames
                                                                 : 0;
    for (std::size_t k = 0; k < bad; ++k) machine_.update(FrameQuality::Bad, false, config_.reacquisition.enabled);
    if (s.state != TrackingState::Tracking) doubt_since_stamp_ = s.stamp;
  }
  warm_frames_left_ = s.state == TrackingState::Tracking ? config_.state.warm_start_frames : 0;
  // 4 the last frame, as if this Localizer had used it
  has_last_ = true;
  last_stamp_ = s.stamp;
  last_prior_ = s.odometry;
  last_estimate_ = graph_.newestPose();
  return true;
}

bool Localizer::reinitialise(const InitialPose& initial, const InitialPoseSearch& search) {
  validateInitialPoseSearch(search);
  if (!initialPoseProblem(initial).empty()) return false;
  reset();  // INITIALIZING, empty window and history
  has_initial_ = true;
  initial_ = initial;
  initial_area_ = initialPoseSearchArea(initial, search);
  return true;
}

}  // namespace lanegeo::core
