// The one list of Localizer parameters the YAML loader knows: visit(key, field) for each.
// Keep it in the order and with the names of the structs in lib/core.
#pragma once

#include "lanegeo/core/localizer_config.hpp"

namespace lanegeo::io::detail {

template <class Visitor>
void visitLocalizerFields(core::LocalizerConfig& c, Visitor&& v) {
  v("map.dalmr.resample_step_m", c.map.dalmr.resample_step_m);
  v("map.dalmr.delta_angle_weight_m_per_rad", c.map.dalmr.delta_angle_weight_m_per_rad);
  v("map.min_segment_m", c.map.min_segment_m);
  v("map.max_points_per_marking", c.map.max_points_per_marking);
  v("map.end_join_radius_m", c.map.end_join_radius_m);
  v("map.max_dash_length_m", c.map.max_dash_length_m);

  v("self_tuning.enabled", c.self_tuning.enabled);
  v("self_tuning.s_min_per_m", c.self_tuning.s_min_per_m);
  v("self_tuning.entropy.entropy_step_m", c.self_tuning.entropy.entropy_step_m);

  v("dcsac.search_x_m", c.dcsac.search_x_m);
  v("dcsac.search_y_m", c.dcsac.search_y_m);
  v("dcsac.search_yaw_rad", c.dcsac.search_yaw_rad);
  v("dcsac.inlier_threshold_m", c.dcsac.inlier_threshold_m);
  v("dcsac.pair_tolerance_m", c.dcsac.pair_tolerance_m);
  v("dcsac.min_pair_distance_m", c.dcsac.min_pair_distance_m);
  v("dcsac.tangent_tolerance_rad", c.dcsac.tangent_tolerance_rad);
  v("dcsac.association_max_angle_rad", c.dcsac.association_max_angle_rad);
  v("dcsac.max_hypotheses", c.dcsac.max_hypotheses);
  v("dcsac.map_pairs_per_sample", c.dcsac.map_pairs_per_sample);
  v("dcsac.max_candidates_per_point", c.dcsac.max_candidates_per_point);
  v("dcsac.score_points", c.dcsac.score_points);
  v("dcsac.stop_confidence", c.dcsac.stop_confidence);
  v("dcsac.stop_min_pairs", c.dcsac.stop_min_pairs);
  v("dcsac.refit_iterations", c.dcsac.refit_iterations);
  v("dcsac.time_budget_ms", c.dcsac.time_budget_ms);

  v("covariance.enabled", c.covariance.enabled);
  v("covariance.window_frames", c.covariance.window_frames);
  v("covariance.min_samples", c.covariance.min_samples);
  v("covariance.floor_sigma_xy_m", c.covariance.floor_sigma_xy_m);
  v("covariance.floor_sigma_yaw_rad", c.covariance.floor_sigma_yaw_rad);
  v("covariance.initial_sigma_xy_m", c.covariance.initial_sigma_xy_m);
  v("covariance.initial_sigma_yaw_rad", c.covariance.initial_sigma_yaw_rad);
  v("covariance.detection_sigma_m", c.covariance.detection_sigma_m);
  v("covariance.fixed_sigma_m", c.covariance.fixed_sigma_m);
  v("covariance.map_line_sigma_m", c.covariance.map_line_sigma_m);

  v("graph.window_frames", c.graph.window_frames);
  v("graph.odometry_sigma_translation_m", c.graph.odometry_sigma_translation_m);
  v("graph.odometry_sigma_translation_per_m", c.graph.odometry_sigma_translation_per_m);
  v("graph.odometry_sigma_yaw_rad", c.graph.odometry_sigma_yaw_rad);
  v("graph.initial_sigma_xy_m", c.graph.initial_sigma_xy_m);
  v("graph.initial_sigma_yaw_rad", c.graph.initial_sigma_yaw_rad);
  v("graph.point_to_line", c.graph.point_to_line);
  v("graph.report_residual_scale", c.graph.report_residual_scale);
  v("graph.report_residual_scale_floor", c.graph.report_residual_scale_floor);
  v("graph.nonholonomic_report_sigma_mps", c.graph.nonholonomic_report_sigma_mps);
  v("graph.max_landmarks_per_frame", c.graph.max_landmarks_per_frame);
  v("graph.robust_loss", c.graph.robust_loss);
  v("graph.huber_delta_sigma", c.graph.huber_delta_sigma);
  v("graph.dcs_phi", c.graph.dcs_phi);
  v("graph.gnc_noise_bound_sigma", c.graph.gnc_noise_bound_sigma);
  v("graph.gnc_final_mu", c.graph.gnc_final_mu);
  v("graph.gnc_mu_factor", c.graph.gnc_mu_factor);
  v("graph.end_cauchy_scale_sigma", c.graph.end_cauchy_scale_sigma);
  v("graph.absolute_prior_sigma_xy_m", c.graph.absolute_prior_sigma_xy_m);
  v("graph.absolute_prior_sigma_yaw_rad", c.graph.absolute_prior_sigma_yaw_rad);
  v("graph.motion_prior_sigma_accel_mps2", c.graph.motion_prior_sigma_accel_mps2);
  v("graph.motion_prior_sigma_lateral_mps2", c.graph.motion_prior_sigma_lateral_mps2);
  v("graph.nonholonomic_sigma_mps", c.graph.nonholonomic_sigma_mps);
  v("graph.solver", c.graph.solver);
  v("graph.max_iterations", c.graph.max_iterations);
  v("graph.max_solver_time_s", c.graph.max_solver_time_s);

  v("ends.enabled", c.ends.enabled);
  v("ends.match_radius_m", c.ends.match_radius_m);
  v("ends.ambiguity_margin_m", c.ends.ambiguity_margin_m);
  v("ends.edge_margin_m", c.ends.edge_margin_m);
  v("ends.min_polyline_length_m", c.ends.min_polyline_length_m);
  v("ends.min_direction_cos", c.ends.min_direction_cos);
  v("ends.max_per_frame", c.ends.max_per_frame);
  v("ends.require_known_type", c.ends.require_known_type);
  v("ends.continuation_max_gap_m", c.ends.continuation_max_gap_m);
  v("ends.continuation_lateral_m", c.ends.continuation_lateral_m);
  v("ends.position_sigma_m", c.ends.position_sigma_m);
  v("ends.gap_tolerance_m", c.ends.gap_tolerance_m);

  v("relocalization.enabled", c.relocalization.enabled);
  v("relocalization.jump_translation_m", c.relocalization.jump_translation_m);
  v("relocalization.jump_yaw_rad", c.relocalization.jump_yaw_rad);
  v("relocalization.min_search_fraction", c.relocalization.min_search_fraction);
  v("relocalization.min_inlier_ratio", c.relocalization.min_inlier_ratio);
  v("relocalization.min_history_points", c.relocalization.min_history_points);

  v("history.window_s", c.history.window_s);
  v("history.max_travel_m", c.history.max_travel_m);
  v("history.max_frames", c.history.max_frames);
  v("history.points_per_frame", c.history.points_per_frame);
  v("history.max_prior_step_m", c.history.max_prior_step_m);
  v("history.max_prior_step_yaw_rad", c.history.max_prior_step_yaw_rad);
  v("history.multi_frame_association", c.history.multi_frame_association);
  v("history.sparse_below_points", c.history.sparse_below_points);
  v("history.max_submap_points", c.history.max_submap_points);

  v("reacquisition.enabled", c.reacquisition.enabled);
  v("reacquisition.period_frames", c.reacquisition.period_frames);
  v("reacquisition.min_frames", c.reacquisition.min_frames);
  v("reacquisition.min_points", c.reacquisition.min_points);
  v("reacquisition.max_points", c.reacquisition.max_points);
  v("reacquisition.initial_extent_m", c.reacquisition.initial_extent_m);
  v("reacquisition.growth_m_per_s", c.reacquisition.growth_m_per_s);
  v("reacquisition.max_extent_m", c.reacquisition.max_extent_m);
  v("reacquisition.yaw_extent_rad", c.reacquisition.yaw_extent_rad);
  v("reacquisition.coarse_step_m", c.reacquisition.coarse_step_m);
  v("reacquisition.max_yaw_step_rad", c.reacquisition.max_yaw_step_rad);
  v("reacquisition.max_hypotheses", c.reacquisition.max_hypotheses);
  v("reacquisition.max_seeds", c.reacquisition.max_seeds);
  v("reacquisition.inlier_radius_m", c.reacquisition.inlier_radius_m);
  v("reacquisition.fine_step_m", c.reacquisition.fine_step_m);
  v("reacquisition.fine_inlier_m", c.reacquisition.fine_inlier_m);
  v("reacquisition.field_cell_m", c.reacquisition.field_cell_m);
  v("reacquisition.min_matched_fraction", c.reacquisition.min_matched_fraction);
  v("reacquisition.ambiguity_margin", c.reacquisition.ambiguity_margin);
  v("reacquisition.distinct_m", c.reacquisition.distinct_m);
  v("reacquisition.ridge_max_angle_rad", c.reacquisition.ridge_max_angle_rad);

  v("state.min_inliers", c.state.min_inliers);
  v("state.min_inlier_ratio", c.state.min_inlier_ratio);
  v("state.min_inliers_floor", c.state.min_inliers_floor);
  v("state.init_frames", c.state.init_frames);
  v("state.init_requires_reacquisition", c.state.init_requires_reacquisition);
  v("state.init_fallback_frames", c.state.init_fallback_frames);
  v("state.degrade_after_frames", c.state.degrade_after_frames);
  v("state.lost_after_frames", c.state.lost_after_frames);
  v("state.recover_after_frames", c.state.recover_after_frames);
  v("state.lost_search_scale", c.state.lost_search_scale);
  v("state.warm_start_frames", c.state.warm_start_frames);
  v("state.warm_start_search_scale", c.state.warm_start_search_scale);

  v("input.max_points_per_polyline", c.input.max_points_per_polyline);
  v("input.max_points_per_frame", c.input.max_points_per_frame);
  v("input.max_polylines_per_frame", c.input.max_polylines_per_frame);
  v("input.max_detection_range_m", c.input.max_detection_range_m);
  v("input.max_abs_coordinate_m", c.input.max_abs_coordinate_m);
  v("input.min_segment_m", c.input.min_segment_m);
  v("input.local_map_max_radius_m", c.input.local_map_max_radius_m);
  v("input.max_prior_jump_m", c.input.max_prior_jump_m);
  v("input.prior_jump_restart_frames", c.input.prior_jump_restart_frames);
  v("input.use_marking_type", c.input.use_marking_type);
}

}  // namespace lanegeo::io::detail
