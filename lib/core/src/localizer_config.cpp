#include "lanegeo/core/localizer_config.hpp"

#include <cmath>
#include <stdexcept>

namespace lanegeo::core {

std::vector<std::string> presetNames() {
  return {"nn", "dcsac", "self_tuning", "self_tuning_cov", "dcs", "gnc", "convex_relaxation"};
}

LocalizerConfig presetConfig(const std::string& name) {
  LocalizerConfig c;  // defaults = the full method (self_tuning_cov)
  c.preset = name;
  if (name == "self_tuning_cov") return c;
  if (name == "self_tuning") {
    c.covariance.enabled = false;
    return c;
  }
  // Baselines of the paper's Tables II/III. Only what the paper varies varies: the search
  // area Φ is static (no self-tuning), no covariance adjustment (a fixed σ), and for dcs,
  // gnc and convex_relaxation the robust back-end. Everything else is the full method's:
  // point-to-line residuals and marking ends, the window and its priors, the tracking state
  // machine with re-acquisition and relocalisation, multi-frame association, the
  // association's tangent test (issue 14: a like-for-like comparison).
  c.self_tuning.enabled = false;
  c.covariance.enabled = false;
  if (name == "nn") {
    c.dcsac.search_x_m = c.dcsac.search_y_m = c.dcsac.search_yaw_rad = 0.0;  // Φ = 0
    return c;
  }
  if (name == "dcsac") return c;  // static Φ = (5 m, 5 m, 0.2 rad)
  // dcs / gnc / convex_relaxation: static DC-SAC associations, outliers left to the back-end.
  if (name == "dcs") {
    c.graph.robust_loss = RobustLoss::Dcs;
    return c;
  }
  if (name == "gnc") {
    c.graph.robust_loss = RobustLoss::GncTls;
    return c;
  }
  if (name == "convex_relaxation") {  // needs lib/relax's selector (offline tools)
    c.graph.robust_loss = RobustLoss::ConvexRelaxation;
    // Its SDP chooses the inliers without the non-holonomic prior, and the window solved
    // with the prior from that choice jumped between the along-track aliases of HD roads:
    // RPE 0.19-0.33 m on motorway and rural HD seeds 4-5 against 0.11-0.13 m without it
    // (aerial: the same within 3 mm). The relaxation is compared without it (README.md).
    c.graph.nonholonomic_sigma_mps = 0.0;
    return c;
  }
  std::string valid;
  for (const std::string& n : presetNames()) valid += (valid.empty() ? "" : ", ") + n;
  throw std::invalid_argument("presetConfig: unknown preset '" + name + "' (valid: " + valid + ")");
}

namespace {
void require(bool ok, const char* field, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("LocalizerConfig: ") + field + " " + what);
}
bool finiteNonNeg(double v) { return std::isfinite(v) && v >= 0.0; }
bool finitePos(double v) { return std::isfinite(v) && v > 0.0; }
bool unitInterval(double v) { return std::isfinite(v) && v >= 0.0 && v <= 1.0; }

void validateDcSac(const DcSacConfig& d) {
  require(finiteNonNeg(d.search_x_m), "dcsac.search_x_m", "must be >= 0");
  require(finiteNonNeg(d.search_y_m), "dcsac.search_y_m", "must be >= 0");
  require(finiteNonNeg(d.search_yaw_rad) && d.search_yaw_rad < 1.5, "dcsac.search_yaw_rad",
          "must be in [0, 1.5)");
  require(finitePos(d.inlier_threshold_m), "dcsac.inlier_threshold_m", "must be > 0");
  require(finitePos(d.pair_tolerance_m), "dcsac.pair_tolerance_m", "must be > 0");
  require(finiteNonNeg(d.min_pair_distance_m), "dcsac.min_pair_distance_m", "must be >= 0");
  require(finiteNonNeg(d.tangent_tolerance_rad) && d.tangent_tolerance_rad < 1.5,
          "dcsac.tangent_tolerance_rad", "must be in [0, 1.5)");
  require(std::isfinite(d.association_max_angle_rad) && d.association_max_angle_rad > 0.0,
          "dcsac.association_max_angle_rad", "must be > 0 (pi/2 or more: any tangent)");
  require(d.max_hypotheses >= 1, "dcsac.max_hypotheses", "must be >= 1");
  require(d.map_pairs_per_sample >= 1, "dcsac.map_pairs_per_sample", "must be >= 1");
  require(d.max_candidates_per_point >= 1, "dcsac.max_candidates_per_point", "must be >= 1");
  require(d.score_points >= 1, "dcsac.score_points", "must be >= 1");
  require(std::isfinite(d.stop_confidence) && d.stop_confidence >= 0.0 && d.stop_confidence < 1.0,
          "dcsac.stop_confidence", "must be in [0, 1) (0: no adaptive stop)");
  require(d.stop_min_pairs >= 1, "dcsac.stop_min_pairs", "must be >= 1");
  require(d.refit_iterations <= 100, "dcsac.refit_iterations", "must be <= 100");
  require(finiteNonNeg(d.time_budget_ms), "dcsac.time_budget_ms", "must be >= 0 (0: no limit)");
}

void validateCovariance(const CovarianceConfig& c) {
  require(c.window_frames >= 2, "covariance.window_frames", "must be >= 2");
  require(c.min_samples >= 2 && c.min_samples <= c.window_frames, "covariance.min_samples",
          "must be in [2, covariance.window_frames]");
  require(finitePos(c.floor_sigma_xy_m), "covariance.floor_sigma_xy_m", "must be > 0");
  require(finitePos(c.floor_sigma_yaw_rad), "covariance.floor_sigma_yaw_rad", "must be > 0");
  require(finitePos(c.initial_sigma_xy_m), "covariance.initial_sigma_xy_m", "must be > 0");
  require(finitePos(c.initial_sigma_yaw_rad), "covariance.initial_sigma_yaw_rad", "must be > 0");
  require(finitePos(c.detection_sigma_m), "covariance.detection_sigma_m", "must be > 0");
  require(finitePos(c.fixed_sigma_m), "covariance.fixed_sigma_m", "must be > 0");
  require(std::isfinite(c.map_line_sigma_m) && c.map_line_sigma_m >= 0.0, "covariance.map_line_sigma_m", "must be >= 0");
}

void validateGraph(const WindowGraphConfig& g) {
  require(g.window_frames >= 2, "graph.window_frames", "must be >= 2");
  require(finitePos(g.odometry_sigma_translation_m), "graph.odometry_sigma_translation_m", "must be > 0");
  require(finiteNonNeg(g.odometry_sigma_translation_per_m), "graph.odometry_sigma_translation_per_m", "must be >= 0");
  require(finitePos(g.odometry_sigma_yaw_rad), "graph.odometry_sigma_yaw_rad", "must be > 0");
  require(finitePos(g.initial_sigma_xy_m), "graph.initial_sigma_xy_m", "must be > 0");
  require(finitePos(g.initial_sigma_yaw_rad), "graph.initial_sigma_yaw_rad", "must be > 0");
  require(finitePos(g.absolute_prior_sigma_xy_m), "graph.absolute_prior_sigma_xy_m", "must be > 0");
  require(finitePos(g.absolute_prior_sigma_yaw_rad), "graph.absolute_prior_sigma_yaw_rad", "must be > 0");
  require(std::isfinite(g.motion_prior_sigma_accel_mps2), "graph.motion_prior_sigma_accel_mps2",
          "must be finite (<= 0 disables it)");
  require(std::isfinite(g.motion_prior_sigma_lateral_mps2), "graph.motion_prior_sigma_lateral_mps2",
          "must be finite (<= 0: graph.motion_prior_sigma_accel_mps2)");
  require(std::isfinite(g.nonholonomic_sigma_mps), "graph.nonholonomic_sigma_mps", "must be finite (<= 0 disables it)");
  require(finiteNonNeg(g.nonholonomic_report_sigma_mps), "graph.nonholonomic_report_sigma_mps", "must be >= 0");
  require(finitePos(g.report_residual_scale_floor), "graph.report_residual_scale_floor", "must be > 0");
  require(g.max_landmarks_per_frame >= 1, "graph.max_landmarks_per_frame", "must be >= 1");
  require(g.robust_loss == RobustLoss::None || g.robust_loss == RobustLoss::Huber ||
              g.robust_loss == RobustLoss::Dcs || g.robust_loss == RobustLoss::GncTls ||
              g.robust_loss == RobustLoss::ConvexRelaxation,
          "graph.robust_loss", "must be none, huber, dcs, gnc_tls or convex_relaxation");
  require(finitePos(g.huber_delta_sigma), "graph.huber_delta_sigma", "must be > 0");
  require(finitePos(g.dcs_phi), "graph.dcs_phi", "must be > 0");
  require(finitePos(g.gnc_noise_bound_sigma), "graph.gnc_noise_bound_sigma", "must be > 0");
  require(finitePos(g.gnc_final_mu), "graph.gnc_final_mu", "must be > 0");
  require(std::isfinite(g.gnc_mu_factor) && g.gnc_mu_factor > 1.0, "graph.gnc_mu_factor", "must be > 1");
  require(std::isfinite(g.end_cauchy_scale_sigma), "graph.end_cauchy_scale_sigma",
          "must be finite (<= 0 disables it)");
  require(g.solver == WindowSolver::DenseLm || g.solver == WindowSolver::Ceres, "graph.solver",
          "must be dense_lm or ceres");
  require(g.max_iterations >= 1, "graph.max_iterations", "must be >= 1");
  require(finiteNonNeg(g.max_solver_time_s), "graph.max_solver_time_s", "must be >= 0 (0: no limit)");
}

void validateEnds(const MarkingEndConfig& e) {
  require(finitePos(e.match_radius_m), "ends.match_radius_m", "must be > 0");
  require(finiteNonNeg(e.ambiguity_margin_m), "ends.ambiguity_margin_m", "must be >= 0");
  require(finiteNonNeg(e.edge_margin_m), "ends.edge_margin_m", "must be >= 0");
  require(finiteNonNeg(e.min_polyline_length_m), "ends.min_polyline_length_m", "must be >= 0");
  require(std::isfinite(e.min_direction_cos) && std::abs(e.min_direction_cos) <= 1.0,
          "ends.min_direction_cos", "must be in [-1, 1]");
  require(finiteNonNeg(e.continuation_lateral_m), "ends.continuation_lateral_m", "must be >= 0");
  require(finiteNonNeg(e.continuation_max_gap_m), "ends.continuation_max_gap_m", "must be >= 0");
  require(finiteNonNeg(e.gap_tolerance_m), "ends.gap_tolerance_m", "must be >= 0");
  require(finiteNonNeg(e.position_sigma_m), "ends.position_sigma_m", "must be >= 0");
}

void validateStateAndInput(const StateConfig& s, const InputConfig& in) {
  validateStateConfig(s);  // tracking_state.hpp
  require(in.max_points_per_polyline >= 2, "input.max_points_per_polyline", "must be >= 2");
  require(in.max_points_per_frame >= 2, "input.max_points_per_frame", "must be >= 2");
  require(in.max_polylines_per_frame >= 1, "input.max_polylines_per_frame", "must be >= 1");
  require(finitePos(in.max_detection_range_m), "input.max_detection_range_m", "must be > 0");
  require(finitePos(in.max_abs_coordinate_m), "input.max_abs_coordinate_m", "must be > 0");
  require(finitePos(in.max_prior_jump_m), "input.max_prior_jump_m", "must be > 0");
  require(in.prior_jump_restart_frames >= 1, "input.prior_jump_restart_frames", "must be >= 1");
  require(finiteNonNeg(in.min_segment_m), "input.min_segment_m", "must be >= 0");
  require(finitePos(in.local_map_max_radius_m), "input.local_map_max_radius_m", "must be > 0");
}
}  // namespace

void validateConfig(const LocalizerConfig& c) {
  validateLaneMapConfig(c.map, "LocalizerConfig", "map.");
  require(std::isfinite(c.self_tuning.s_min_per_m) && c.self_tuning.s_min_per_m < 0.0,
          "self_tuning.s_min_per_m", "must be finite and < 0");
  require(finitePos(c.self_tuning.entropy.entropy_step_m), "self_tuning.entropy.entropy_step_m", "must be > 0");
  validateDcSac(c.dcsac);
  validateCovariance(c.covariance);
  validateGraph(c.graph);
  validateEnds(c.ends);
  const RelocalizationConfig& r = c.relocalization;
  require(finitePos(r.jump_translation_m), "relocalization.jump_translation_m", "must be > 0");
  require(finitePos(r.jump_yaw_rad), "relocalization.jump_yaw_rad", "must be > 0");
  require(unitInterval(r.min_search_fraction), "relocalization.min_search_fraction", "must be in [0, 1]");
  require(unitInterval(r.min_inlier_ratio), "relocalization.min_inlier_ratio", "must be in [0, 1]");
  validateStateAndInput(c.state, c.input);
  validateDetectionHistoryConfig(c.history);
  validateReacquisitionConfig(c.reacquisition);
}

}  // namespace lanegeo::core
