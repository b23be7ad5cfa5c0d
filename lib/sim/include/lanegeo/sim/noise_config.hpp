// The default noise model: as hard as issue 4 states. Do not weaken the defaults; the methods
// are judged on drives simulated with them.
#pragma once

namespace lanegeo::sim {

/// Prior ("odometry") pose of frame i, world frame (see odometry_model.hpp):
///   position_i = p_gt_i + b_i + r_i,     yaw_i = yaw_gt_i + b_theta_i + r_theta_i
/// b: first-order Gauss-Markov bias per world axis; r: local error driven by per-frame
/// increments (0.5 % of the distance driven in the frame, per vehicle axis; 0.03 deg per frame)
/// and bounded by leaking with `local_correlation_time_s`.
struct OdometryNoiseConfig {
  double bias_translation_sigma_m = 2.5;             // stationary sigma, each world axis
  double bias_translation_correlation_time_s = 90.0;
  double bias_heading_sigma_deg = 0.4;
  double bias_heading_correlation_time_s = 90.0;
  double local_translation_noise_fraction = 0.005;  // sigma per axis / distance of the frame
  double local_heading_noise_deg_per_frame = 0.03;  // sigma of the per-frame heading increment
  double local_correlation_time_s = 90.0;           // leak of the accumulated local error
  /// 0 (default): the bias processes step at every frame, exactly the first-order process.
  /// > 0: they are drawn at this period (e.g. a 1 Hz GNSS) and interpolated linearly between,
  /// which keeps the same sigma and tau at the knots but makes the prior smooth between them.
  double bias_update_period_s = 0.0;
};

/// Detections are generated from the TRUE pose, in the vehicle frame (x forward, y left).
struct DetectionNoiseConfig {
  double min_x_m = 3.0;   // visible area: x in [min_x_m, max_x_m], |y| <= max_abs_y_m
  double max_x_m = 30.0;
  double max_abs_y_m = 12.0;
  double point_spacing_m = 1.0;         // along each detected piece (approximately)
  double point_noise_sigma_m = 0.05;    // Gaussian, each coordinate of each point
  double min_piece_length_m = 0.5;      // shorter visible pieces are not reported
  double marking_drop_probability = 0.15;  // a whole map marking missed in a frame
  double occlusion_probability = 0.15;     // per visible marking and frame: one gap cut out
  double occlusion_min_length_m = 2.0;
  double occlusion_max_length_m = 10.0;
  int false_positives_min_per_frame = 0;
  int false_positives_max_per_frame = 2;   // uniform count in [min, max]
  double false_positive_parallel_fraction = 0.5;  // copies of a real detection, shifted sideways
  double parallel_offset_min_m = 0.5;
  double parallel_offset_max_m = 1.5;
  double false_positive_min_length_m = 3.0;  // free false positives (tar seams, kerbs, arrows)
  double false_positive_max_length_m = 15.0;
  double empty_frame_probability = 0.05;     // frames where nothing at all is reported
  double confidence_min = 0.5;  // confidence drawn uniformly in [min, 1], same for false ones
  // Envelope features (noise_profiles.hpp); the defaults keep the model above unchanged, draw
  // for draw.
  /// 1 (default): a marking is missed independently in every frame. > 1: missing is
  /// persistent, a two-state Markov chain per map marking advanced in every frame the marking
  /// is visible: a missed marking stays missed for this many frames on average (geometric
  /// runs), and marking_drop_probability is the long-run share of frames it is missed.
  double marking_drop_mean_run_frames = 1.0;
  /// > empty_frame_probability: the drive's empty-frame probability is drawn once, uniformly
  /// in [empty_frame_probability, empty_frame_probability_max] (RngStream::Envelope).
  double empty_frame_probability_max = 0.0;
  double label_unknown_probability = 0.0;  // per real detection: type reported Unknown
  double label_wrong_probability = 0.0;    //   or the other one of Solid / Dashed
  /// > 0: two visible markings running side by side closer than this (a double line) are
  /// reported as one Solid line midway between them.
  double double_line_merge_distance_m = 0.0;
};

struct NoiseConfig {
  OdometryNoiseConfig odometry;
  DetectionNoiseConfig detections;
};

}  // namespace lanegeo::sim
