#include "lanegeo/core/localizer_config.hpp"

#include <cmath>
#include <stdexcept>

namespace lanegeo::core {

std::vector<std::string> presetNames() {
  return {"nn", "dcsac", "self_tuning", "self_tuning_cov", "dcs", "gnc"};
}

LocalizerConfig presetConfig(const std::string& name) {
  LocalizerConfig c;  // defaults = the full method (self_tuning_cov)
  c.preset = name;
  if (name == "self_tuning_cov") return c;
  if (name == "self_tuning") {
    c.covariance.enabled = false;
    return c;
  }
  // Baselines of the paper's Tables II/III: no self-tuning, no covariance adjustment,
  // Eq. 1 point-to-point as written (the baselines are the paper's, not our improvements).
  c.self_tuning.enabled = false;
  c.covariance.enabled = false;
  c.graph.point_to_line = false;
  c.reacquisition.enabled = false;  // ours, not the paper's
  c.history.multi_frame_association = false;
  if (name == "nn") {
    c.dcsac.search_x_m = c.dcsac.search_y_m = c.dcsac.search_yaw_rad = 0.0;  // Φ = 0
    c.relocalization.enabled = false;
    return c;
  }
  if (name == "dcsac") return c;  // static Φ = (5 m, 5 m, 0.2 rad)
  // dcs / gnc: static DC-SAC associations, outliers left to the robust back-end.
  c.relocalization.enabled = false;
  if (name == "dcs") {
    c.graph.robust_loss = RobustLoss::Dcs;
    return c;
  }
  if (name == "gnc") {
    c.graph.robust_loss = RobustLoss::GncTls;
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
}  // namespace

void validateConfig(const LocalizerConfig& c) {
  require(std::isfinite(c.self_tuning.s_min_per_m) && c.self_tuning.s_min_per_m < 0.0,
          "self_tuning.s_min_per_m", "must be finite and < 0");
  require(finitePos(c.self_tuning.entropy.entropy_step_m), "self_tuning.entropy.entropy_step_m", "must be > 0");
  require(finiteNonNeg(c.dcsac.search_x_m), "dcsac.search_x_m", "must be >= 0");
  require(finiteNonNeg(c.dcsac.search_y_m), "dcsac.search_y_m", "must be >= 0");
  require(finiteNonNeg(c.dcsac.search_yaw_rad) && c.dcsac.search_yaw_rad < 1.5,
          "dcsac.search_yaw_rad", "must be in [0, 1.5)");
  require(finitePos(c.dcsac.inlier_threshold_m), "dcsac.inlier_threshold_m", "must be > 0");
  require(finitePos(c.dcsac.pair_tolerance_m), "dcsac.pair_tolerance_m", "must be > 0");
  require(finiteNonNeg(c.dcsac.min_pair_distance_m), "dcsac.min_pair_distance_m", "must be >= 0");
  require(c.dcsac.max_hypotheses >= 1, "dcsac.max_hypotheses", "must be >= 1");
  require(c.dcsac.score_points >= 1, "dcsac.score_points", "must be >= 1");
  require(finitePos(c.dcsac.time_budget_ms), "dcsac.time_budget_ms", "must be > 0");
  require(c.covariance.window_frames >= 2, "covariance.window_frames", "must be >= 2");
  require(finitePos(c.covariance.floor_sigma_xy_m), "covariance.floor_sigma_xy_m", "must be > 0");
  require(finitePos(c.covariance.floor_sigma_yaw_rad), "covariance.floor_sigma_yaw_rad", "must be > 0");
  require(finitePos(c.covariance.initial_sigma_xy_m), "covariance.initial_sigma_xy_m", "must be > 0");
  require(finitePos(c.covariance.initial_sigma_yaw_rad), "covariance.initial_sigma_yaw_rad", "must be > 0");
  require(finitePos(c.covariance.detection_sigma_m), "covariance.detection_sigma_m", "must be > 0");
  require(finitePos(c.covariance.fixed_sigma_m), "covariance.fixed_sigma_m", "must be > 0");
  require(c.graph.window_frames >= 2, "graph.window_frames", "must be >= 2");
  require(finitePos(c.graph.odometry_sigma_translation_m), "graph.odometry_sigma_translation_m", "must be > 0");
  require(finiteNonNeg(c.graph.odometry_sigma_translation_per_m), "graph.odometry_sigma_translation_per_m", "must be >= 0");
  require(finitePos(c.graph.odometry_sigma_yaw_rad), "graph.odometry_sigma_yaw_rad", "must be > 0");
  require(finitePos(c.graph.initial_sigma_xy_m), "graph.initial_sigma_xy_m", "must be > 0");
  require(finitePos(c.graph.initial_sigma_yaw_rad), "graph.initial_sigma_yaw_rad", "must be > 0");
  require(c.graph.max_landmarks_per_frame >= 1, "graph.max_landmarks_per_frame", "must be >= 1");
  require(finitePos(c.graph.huber_delta_sigma), "graph.huber_delta_sigma", "must be > 0");
  require(finitePos(c.graph.dcs_phi), "graph.dcs_phi", "must be > 0");
  require(finitePos(c.graph.gnc_noise_bound_sigma), "graph.gnc_noise_bound_sigma", "must be > 0");
  require(std::isfinite(c.graph.gnc_mu_factor) && c.graph.gnc_mu_factor > 1.0, "graph.gnc_mu_factor", "must be > 1");
  require(c.graph.max_iterations >= 1, "graph.max_iterations", "must be >= 1");
  require(finitePos(c.graph.max_solver_time_s), "graph.max_solver_time_s", "must be > 0");
  require(finitePos(c.ends.match_radius_m), "ends.match_radius_m", "must be > 0");
  require(finiteNonNeg(c.ends.ambiguity_margin_m), "ends.ambiguity_margin_m", "must be >= 0");
  require(finiteNonNeg(c.ends.edge_margin_m), "ends.edge_margin_m", "must be >= 0");
  require(finiteNonNeg(c.ends.min_polyline_length_m), "ends.min_polyline_length_m", "must be >= 0");
  require(std::isfinite(c.ends.min_direction_cos) && std::abs(c.ends.min_direction_cos) <= 1.0,
          "ends.min_direction_cos", "must be in [-1, 1]");
  validateStateConfig(c.state);
  validateDetectionHistoryConfig(c.history);
  validateReacquisitionConfig(c.reacquisition);
  require(c.input.max_points_per_polyline >= 2, "input.max_points_per_polyline", "must be >= 2");
  require(c.input.max_points_per_frame >= 2, "input.max_points_per_frame", "must be >= 2");
  require(finitePos(c.input.max_detection_range_m), "input.max_detection_range_m", "must be > 0");
  require(finitePos(c.input.max_abs_coordinate_m), "input.max_abs_coordinate_m", "must be > 0");
  require(finitePos(c.input.max_prior_jump_m), "input.max_prior_jump_m", "must be > 0");
  require(finiteNonNeg(c.input.min_segment_m), "input.min_segment_m", "must be >= 0");
  require(finitePos(c.input.local_map_max_radius_m), "input.local_map_max_radius_m", "must be > 0");
}

}  // namespace lanegeo::core
