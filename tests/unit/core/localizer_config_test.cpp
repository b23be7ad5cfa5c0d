// validateConfig: every field of LocalizerConfig broken once, the message names it; the map
// section shares LaneMap's validator; LaneMapConfig equality compares every field.
#include "lanegeo/core/localizer_config.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

namespace lanegeo::core {
namespace {

struct BrokenField {
  std::string field;  // the dotted name the message must contain
  std::function<void(LocalizerConfig&)> breakIt;
};

std::string errorOf(const LocalizerConfig& c) {
  try {
    validateConfig(c);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return {};
}

class ValidateConfig : public ::testing::TestWithParam<BrokenField> {};

TEST_P(ValidateConfig, NamesTheBrokenField) {
  LocalizerConfig c;
  ASSERT_EQ(errorOf(c), "");
  GetParam().breakIt(c);
  const std::string e = errorOf(c);
  EXPECT_NE(e.find("LocalizerConfig: " + GetParam().field + " must"), std::string::npos)
      << "message: '" << e << "'";
}

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// clang-format off
const BrokenField kBroken[] = {
  {"map.dalmr.resample_step_m", [](LocalizerConfig& c) { c.map.dalmr.resample_step_m = 0.0; }},
  {"map.dalmr.delta_angle_weight_m_per_rad", [](LocalizerConfig& c) { c.map.dalmr.delta_angle_weight_m_per_rad = -1.0; }},
  {"map.min_segment_m", [](LocalizerConfig& c) { c.map.min_segment_m = kNan; }},
  {"map.max_points_per_marking", [](LocalizerConfig& c) { c.map.max_points_per_marking = 1; }},
  {"map.end_join_radius_m", [](LocalizerConfig& c) { c.map.end_join_radius_m = kInf; }},
  {"map.max_dash_length_m", [](LocalizerConfig& c) { c.map.max_dash_length_m = -0.1; }},
  {"self_tuning.s_min_per_m", [](LocalizerConfig& c) { c.self_tuning.s_min_per_m = 0.1; }},
  {"self_tuning.entropy.entropy_step_m", [](LocalizerConfig& c) { c.self_tuning.entropy.entropy_step_m = 0.0; }},
  {"dcsac.search_x_m", [](LocalizerConfig& c) { c.dcsac.search_x_m = -1.0; }},
  {"dcsac.search_y_m", [](LocalizerConfig& c) { c.dcsac.search_y_m = kNan; }},
  {"dcsac.search_yaw_rad", [](LocalizerConfig& c) { c.dcsac.search_yaw_rad = 2.0; }},
  {"dcsac.inlier_threshold_m", [](LocalizerConfig& c) { c.dcsac.inlier_threshold_m = 0.0; }},
  {"dcsac.pair_tolerance_m", [](LocalizerConfig& c) { c.dcsac.pair_tolerance_m = -0.3; }},
  {"dcsac.min_pair_distance_m", [](LocalizerConfig& c) { c.dcsac.min_pair_distance_m = kInf; }},
  {"dcsac.tangent_tolerance_rad", [](LocalizerConfig& c) { c.dcsac.tangent_tolerance_rad = -0.1; }},
  {"dcsac.association_max_angle_rad", [](LocalizerConfig& c) { c.dcsac.association_max_angle_rad = 0.0; }},
  {"dcsac.max_hypotheses", [](LocalizerConfig& c) { c.dcsac.max_hypotheses = 0; }},
  {"dcsac.map_pairs_per_sample", [](LocalizerConfig& c) { c.dcsac.map_pairs_per_sample = 0; }},
  {"dcsac.max_candidates_per_point", [](LocalizerConfig& c) { c.dcsac.max_candidates_per_point = 0; }},
  {"dcsac.score_points", [](LocalizerConfig& c) { c.dcsac.score_points = 0; }},
  {"dcsac.stop_confidence", [](LocalizerConfig& c) { c.dcsac.stop_confidence = 1.0; }},
  {"dcsac.stop_min_pairs", [](LocalizerConfig& c) { c.dcsac.stop_min_pairs = 0; }},
  {"dcsac.refit_iterations", [](LocalizerConfig& c) { c.dcsac.refit_iterations = 1000; }},
  {"dcsac.time_budget_ms", [](LocalizerConfig& c) { c.dcsac.time_budget_ms = -1.0; }},
  {"covariance.window_frames", [](LocalizerConfig& c) { c.covariance.window_frames = 1; }},
  {"covariance.min_samples", [](LocalizerConfig& c) { c.covariance.min_samples = 11; }},
  {"covariance.floor_sigma_xy_m", [](LocalizerConfig& c) { c.covariance.floor_sigma_xy_m = 0.0; }},
  {"covariance.floor_sigma_yaw_rad", [](LocalizerConfig& c) { c.covariance.floor_sigma_yaw_rad = kNan; }},
  {"covariance.initial_sigma_xy_m", [](LocalizerConfig& c) { c.covariance.initial_sigma_xy_m = -0.5; }},
  {"covariance.initial_sigma_yaw_rad", [](LocalizerConfig& c) { c.covariance.initial_sigma_yaw_rad = 0.0; }},
  {"covariance.detection_sigma_m", [](LocalizerConfig& c) { c.covariance.detection_sigma_m = kInf; }},
  {"covariance.fixed_sigma_m", [](LocalizerConfig& c) { c.covariance.fixed_sigma_m = 0.0; }},
  {"graph.window_frames", [](LocalizerConfig& c) { c.graph.window_frames = 1; }},
  {"graph.odometry_sigma_translation_m", [](LocalizerConfig& c) { c.graph.odometry_sigma_translation_m = 0.0; }},
  {"graph.odometry_sigma_translation_per_m", [](LocalizerConfig& c) { c.graph.odometry_sigma_translation_per_m = -0.01; }},
  {"graph.odometry_sigma_yaw_rad", [](LocalizerConfig& c) { c.graph.odometry_sigma_yaw_rad = 0.0; }},
  {"graph.initial_sigma_xy_m", [](LocalizerConfig& c) { c.graph.initial_sigma_xy_m = kNan; }},
  {"graph.initial_sigma_yaw_rad", [](LocalizerConfig& c) { c.graph.initial_sigma_yaw_rad = 0.0; }},
  {"graph.absolute_prior_sigma_xy_m", [](LocalizerConfig& c) { c.graph.absolute_prior_sigma_xy_m = 0.0; }},
  {"graph.absolute_prior_sigma_yaw_rad", [](LocalizerConfig& c) { c.graph.absolute_prior_sigma_yaw_rad = -0.2; }},
  {"graph.motion_prior_sigma_accel_mps2", [](LocalizerConfig& c) { c.graph.motion_prior_sigma_accel_mps2 = kNan; }},
  {"graph.motion_prior_sigma_lateral_mps2", [](LocalizerConfig& c) { c.graph.motion_prior_sigma_lateral_mps2 = kNan; }},
  {"graph.nonholonomic_sigma_mps", [](LocalizerConfig& c) { c.graph.nonholonomic_sigma_mps = kNan; }},
  {"graph.nonholonomic_report_sigma_mps", [](LocalizerConfig& c) { c.graph.nonholonomic_report_sigma_mps = -0.01; }},
  {"graph.report_residual_scale_floor", [](LocalizerConfig& c) { c.graph.report_residual_scale_floor = 0.0; }},
  {"covariance.map_line_sigma_m", [](LocalizerConfig& c) { c.covariance.map_line_sigma_m = -0.05; }},
  {"graph.max_landmarks_per_frame", [](LocalizerConfig& c) { c.graph.max_landmarks_per_frame = 0; }},
  {"graph.robust_loss", [](LocalizerConfig& c) { c.graph.robust_loss = static_cast<RobustLoss>(17); }},
  {"graph.huber_delta_sigma", [](LocalizerConfig& c) { c.graph.huber_delta_sigma = 0.0; }},
  {"graph.dcs_phi", [](LocalizerConfig& c) { c.graph.dcs_phi = -1.0; }},
  {"graph.gnc_noise_bound_sigma", [](LocalizerConfig& c) { c.graph.gnc_noise_bound_sigma = 0.0; }},
  {"graph.gnc_final_mu", [](LocalizerConfig& c) { c.graph.gnc_final_mu = kInf; }},
  {"graph.gnc_mu_factor", [](LocalizerConfig& c) { c.graph.gnc_mu_factor = 1.0; }},
  {"graph.end_cauchy_scale_sigma", [](LocalizerConfig& c) { c.graph.end_cauchy_scale_sigma = kNan; }},
  {"graph.solver", [](LocalizerConfig& c) { c.graph.solver = static_cast<WindowSolver>(9); }},
  {"graph.max_iterations", [](LocalizerConfig& c) { c.graph.max_iterations = 0; }},
  {"graph.max_solver_time_s", [](LocalizerConfig& c) { c.graph.max_solver_time_s = -1.0; }},
  {"ends.match_radius_m", [](LocalizerConfig& c) { c.ends.match_radius_m = 0.0; }},
  {"ends.ambiguity_margin_m", [](LocalizerConfig& c) { c.ends.ambiguity_margin_m = -0.5; }},
  {"ends.edge_margin_m", [](LocalizerConfig& c) { c.ends.edge_margin_m = kNan; }},
  {"ends.position_sigma_m", [](LocalizerConfig& c) { c.ends.position_sigma_m = -0.1; }},
  {"ends.min_polyline_length_m", [](LocalizerConfig& c) { c.ends.min_polyline_length_m = -1.0; }},
  {"ends.min_direction_cos", [](LocalizerConfig& c) { c.ends.min_direction_cos = 1.5; }},
  {"ends.continuation_lateral_m", [](LocalizerConfig& c) { c.ends.continuation_lateral_m = -0.3; }},
  {"ends.continuation_max_gap_m", [](LocalizerConfig& c) { c.ends.continuation_max_gap_m = kInf; }},
  {"ends.gap_tolerance_m", [](LocalizerConfig& c) { c.ends.gap_tolerance_m = kNan; }},
  {"relocalization.jump_translation_m", [](LocalizerConfig& c) { c.relocalization.jump_translation_m = 0.0; }},
  {"relocalization.jump_yaw_rad", [](LocalizerConfig& c) { c.relocalization.jump_yaw_rad = -0.02; }},
  {"relocalization.min_search_fraction", [](LocalizerConfig& c) { c.relocalization.min_search_fraction = 1.5; }},
  {"relocalization.min_inlier_ratio", [](LocalizerConfig& c) { c.relocalization.min_inlier_ratio = kNan; }},
  {"state.min_inliers", [](LocalizerConfig& c) { c.state.min_inliers = 2; }},
  {"state.init_frames", [](LocalizerConfig& c) { c.state.init_frames = 0; }},
  {"state.degrade_after_frames", [](LocalizerConfig& c) { c.state.degrade_after_frames = 0; }},
  {"state.lost_after_frames", [](LocalizerConfig& c) { c.state.lost_after_frames = 5; }},
  {"state.recover_after_frames", [](LocalizerConfig& c) { c.state.recover_after_frames = 0; }},
  {"state.lost_search_scale", [](LocalizerConfig& c) { c.state.lost_search_scale = 0.5; }},
  {"state.warm_start_search_scale", [](LocalizerConfig& c) { c.state.warm_start_search_scale = 0.0; }},
  {"input.max_points_per_polyline", [](LocalizerConfig& c) { c.input.max_points_per_polyline = 1; }},
  {"input.max_points_per_frame", [](LocalizerConfig& c) { c.input.max_points_per_frame = 0; }},
  {"input.max_polylines_per_frame", [](LocalizerConfig& c) { c.input.max_polylines_per_frame = 0; }},
  {"input.max_detection_range_m", [](LocalizerConfig& c) { c.input.max_detection_range_m = 0.0; }},
  {"input.max_abs_coordinate_m", [](LocalizerConfig& c) { c.input.max_abs_coordinate_m = kInf; }},
  {"input.max_prior_jump_m", [](LocalizerConfig& c) { c.input.max_prior_jump_m = -1.0; }},
  {"input.prior_jump_restart_frames", [](LocalizerConfig& c) { c.input.prior_jump_restart_frames = 0; }},
  {"input.min_segment_m", [](LocalizerConfig& c) { c.input.min_segment_m = kNan; }},
  {"input.local_map_max_radius_m", [](LocalizerConfig& c) { c.input.local_map_max_radius_m = 0.0; }},
};
// clang-format on

std::string testName(const ::testing::TestParamInfo<BrokenField>& info) {
  std::string n = info.param.field;
  for (char& ch : n)
    if (ch == '.') ch = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(EveryField, ValidateConfig, ::testing::ValuesIn(kBroken), testName);

TEST(ValidateConfig, EveryPresetIsValid) {
  for (const std::string& n : presetNames()) EXPECT_EQ(errorOf(presetConfig(n)), "") << n;
}

TEST(LaneMapConfigValidation, LaneMapUsesTheSameValidatorWithoutTheSectionPrefix) {
  LaneMapConfig m;
  m.max_points_per_marking = 1;
  try {
    LaneMap map({}, m);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "LaneMap: max_points_per_marking must be >= 2");
  }
  LocalizerConfig c;
  c.map = m;
  EXPECT_EQ(errorOf(c), "LocalizerConfig: map.max_points_per_marking must be >= 2");
}

TEST(LaneMapConfigEquality, EveryFieldCounts) {
  const LaneMapConfig base;
  EXPECT_TRUE(base == LaneMapConfig{});
  EXPECT_FALSE(base != LaneMapConfig{});
  const std::function<void(LaneMapConfig&)> changes[] = {
      [](LaneMapConfig& m) { m.dalmr.resample_step_m = 0.5; },
      [](LaneMapConfig& m) { m.dalmr.delta_angle_weight_m_per_rad = 1.0; },
      [](LaneMapConfig& m) { m.min_segment_m = 0.02; },
      [](LaneMapConfig& m) { m.max_points_per_marking = 100; },
      [](LaneMapConfig& m) { m.end_join_radius_m = 0.5; },
      [](LaneMapConfig& m) { m.max_dash_length_m = 10.0; },
  };
  for (std::size_t k = 0; k < std::size(changes); ++k) {
    LaneMapConfig other;
    changes[k](other);
    EXPECT_FALSE(base == other) << "field " << k;
    EXPECT_TRUE(base != other) << "field " << k;
  }
}

}  // namespace
}  // namespace lanegeo::core
