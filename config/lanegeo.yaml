# lanegeo configuration: every parameter of lanegeo-service, with its default and unit.
# Three sections: `service` (DDS and the real-time loop), `maps` (which maps may be loaded
# and how they are projected) and `localizer` (the method). A key left out keeps its
# default; an unknown key or a bad value is a start-up error naming the key and the line.
# Relative paths are relative to this file's directory.

service:
  namespace: ""                  # ROS 2 namespace of every topic ("" = none), e.g. car7
  domain_id: 0                   # DDS domain (ROS_DOMAIN_ID), 0..232
  dds_profile: ""                # Fast DDS XML profile; "" = config/fastdds/loopback.xml (loopback only)
  frame_id: map                  # frame_id of the published poses (the same as frames.map: give one)
  node_name: lanegeo_service     # ROS 2 node name: what `~` in a topic name expands with
  frames:                        # REP 105 frames of /tf
    map: map                     # world frame (default: frame_id)
    odom: odom                   # the prior's frame: the odometry pose is odom -> base_link
    base_link: base_link         # the vehicle
    publish: map_to_odom         # per pose on /tf, stamped with the detection stamp:
                                 #   map_to_odom: map -> odom = pose ⊕ prior⁻¹ (map -> base_link = the pose,
                                 #     as AMCL and other localizers publish it)
                                 #   map_to_base_link: map -> base_link = the pose | off: nothing on /tf
  topics:                        # ROS 2 names, resolved as ROS 2 does: /x absolute, ~/x = <namespace>/<node_name>/x,
                                 # otherwise relative to `namespace`; then --remap FROM:=TO (command line).
                                 # Fleet: per-vehicle names (all but diagnostics, load_map) must resolve
                                 # inside each vehicle's namespace
    odometry: odometry           # in, nav_msgs/msg/Odometry (the prior)
    lane_markings: lane_markings # in, lanegeo_msgs/msg/LaneMarkingArray
    georeferenced_pose: georeferenced_pose  # out, geometry_msgs/msg/PoseWithCovarianceStamped
    status: lanegeo/status       # out, lanegeo_msgs/msg/LocalizationStatus
    diagnostics: /diagnostics    # out, diagnostic_msgs/msg/DiagnosticArray
    load_map: load_map           # service, lanegeo_msgs/srv/LoadMap
    tf: ""                       # out, tf2_msgs/msg/TFMessage; "" = /tf (one vehicle), tf (fleet: /<vehicle>/tf)
    initialpose: initialpose     # in, geometry_msgs/msg/PoseWithCovarianceStamped (RViz "2D Pose Estimate")
    markers: lanegeo/markers     # out, visualization_msgs/msg/MarkerArray (when markers.enabled)
  initial_pose:                  # initialpose: re-initialise around the pose, its covariance the search area
    search_sigmas: 3.0           # search half-width per axis (vehicle frame) = this many σ of the covariance
    min_search_m: 0.5            # m, bounds of the translation half-widths
    max_search_m: 12.0           # m
    min_search_yaw_rad: 0.02     # rad, bounds of the yaw half-width
    max_search_yaw_rad: 0.8      # rad
  markers:                       # RViz / Foxglove markers on topics.markers: the local map (line strips, colour
                                 # by type), the detections placed with the estimate, the associations, the search
                                 # area Φ_i, the pose and the state as text; one MarkerArray replaces the last
    enabled: false               # off by default: no marker is built and the Localizer records nothing extra
    max_rate_hz: 2.0             # Hz, (0, 2]: at most this often, by detection stamps and by wall clock
    map_radius_m: 50.0           # m, map markings within this distance of the pose are drawn
  input_reliability: best_effort # odometry/lane_markings readers: best_effort (matches reliable
                                 # and best-effort writers, e.g. ROS 2 sensor data) | reliable
  seed: 1                        # seed of the Localizer's random engine (DC-SAC sampling)
  reply_wait_ms: 1000            # ms, load_map: wait this long for the client's reply reader
  diagnostics_period_s: 1.0      # s, /diagnostics period (also an idle lanegeo/status)
  workers: 0                     # fleet: worker threads running frames (0 = one per core)
  fleet:                         # many vehicles in one process (lanegeo-service --fleet)
    enabled: false               # false: the single-vehicle service under `namespace`
    vehicles: []                 # allow-list of vehicle namespaces (car17 or /car17); [] = any
    pattern: ""                  # ECMAScript regex (<= 256 characters) a namespace (without the leading /) must match; "" = any
                                 # (with both set, either admits a vehicle)
    max_vehicles: 1000           # vehicles served at once; further discovered ones are refused (counted);
                                 # first come, first served: a refused one is served when discovered again
                                 # (a new lane_markings writer) once a slot is free
    max_frame_rate_hz: 50.0      # Hz, a vehicle's frames start at most this often (0 = no cap): one that
                                 # floods costs at most this share of a worker, its excess overflows its queue
    idle_timeout_s: 30.0         # s, a vehicle without odometry or detections this long is retired
                                 # (its readers and writers deleted)
    shard_id: ""                 # this shard's id among the fleet's shards ("" = <host>-<pid>); each
                                 # vehicle is served by one live shard (rendezvous hashing of its name)
    shard_lease_s: 1.0           # s, liveliness lease of the shard's announcement on lanegeo/fleet/shards:
                                 # a shard silent this long is dead, its vehicles go to the others
    join_grace_s: 2.0            # s, a starting shard serves no vehicle until it has seen another shard and
                                 # the live set stayed the same for a quarter of this, or for at most this
                                 # long (alone): it would otherwise serve the others' vehicles twice
    snapshot_period_s: 1.0       # s, each served vehicle's track on lanegeo/fleet/state (TRANSIENT_LOCAL)
    warm_start_max_age_s: 10.0   # s, a vehicle taken over warm-starts from a snapshot at most this old
                                 # (detection stamps); older or none: cold start (INITIALIZING)
  odometry:
    buffer_size: 2000            # odometry samples kept (200 s at 10 Hz)
    max_gap_s: 1.0               # s, never interpolate the prior across a longer gap
    max_extrapolation_s: 0.05    # s, hold the newest/oldest pose this far beyond its stamp
    wait_ms: 100                 # ms, a frame not yet covered by odometry waits this long, then is dropped
                                 # (one more than max_gap_s past the newest odometry pose is dropped at once)
    timeout_s: 1.0               # s, no odometry for longer: state DEGRADED
  detections:
    queue_size: 10               # frames waiting for the worker (per vehicle in a fleet); beyond, the
                                 # oldest is dropped (counted, against that vehicle only)
    timeout_s: 2.0               # s, no detections for longer: state DEGRADED

maps:
  allowed_dirs: [/maps]          # load_map paths must resolve (symlinks, ..) inside one of these
  max_file_mb: 200               # MB, larger map files are refused (PERMISSION_DENIED)
  max_points: 4000000            # DA-LMR points (~4000 km of markings at 1 m, ~250 MB); a map with
                                 # more is refused (INVALID_MAP_DATA) before it is built
  max_requests_per_s: 2.0        # 1/s, load_map requests admitted per second (token bucket); more are
                                 # answered UNDEFINED_FAILURE "refused: ..." and not loaded
  request_burst: 5               # requests, admitted at once after a quiet spell (the bucket's size)
  max_pending_loads: 2           # requests admitted and not yet answered when one arrives (maps load
                                 # one at a time on the map thread); beyond: refused the same way
  untagged_ways_as_unknown: false  # OSM ways without tags count as markings of unknown type
  startup: ""                    # map loaded at start-up ("" = none: wait for load_map)
  projection:                    # lat/lon -> world metres, unless a request gives its own origin
    type: utm                    # utm (world = UTM(origin zone) - UTM(origin)) | local (map in metres)
    origin: {lat: 49.0, lon: 8.4}  # deg

# The method (lanegeo::core::LocalizerConfig). Keys = C++ struct field names; sections =
# struct members (lib/core/include/lanegeo/core/localizer_config.hpp and its includes).
# `preset` selects the starting point; the other keys override fields of that preset.
localizer:

  # Method preset: nn | dcsac | self_tuning | self_tuning_cov (default, the full method) | dcs | gnc
  preset: self_tuning_cov

  # LaneMapConfig: how the map is turned into DA-LMR points (used when building the LaneMap;
  # the Localizer takes the DA-LMR parameters of the map it is given, so both always agree).
  map:
    dalmr:                                  # DalmrConfig (paper Eq. 6)
      resample_step_m: 1.0                  # m, resampling step of map and detections
      delta_angle_weight_m_per_rad: 0.5     # m/rad, w: third coordinate = |Δα| * w
    min_segment_m: 0.01                     # m, closer consecutive points are duplicates
    max_points_per_marking: 200000          # points, cap per map marking after resampling
    end_join_radius_m: 0.3                  # m, another marking this close to an end: not a free end
    max_dash_length_m: 15.0                 # m, dashed ends count only where the map draws single dashes (median and own length at most this)

  # SelfTuningConfig (paper Eq. 8): Φ_i = Φ · min(1, S_i / S_min)
  self_tuning:
    enabled: true                           # false: static Φ every frame (baselines)
    s_min_per_m: -0.3                       # 1/m, S_min (< 0), S normalised per metre of step
    entropy:                                # PseudoEntropyConfig (paper Eq. 7)
      entropy_step_m: 3.0                   # m, detections resampled at this step for S

  # DcSacConfig (paper Sec. IV-B)
  dcsac:
    search_x_m: 5.0                         # m, Φ x_max (vehicle frame, forward)
    search_y_m: 5.0                         # m, Φ y_max (vehicle frame, left)
    search_yaw_rad: 0.2                     # rad, Φ θ_max
    inlier_threshold_m: 0.3                 # m, τ: DA-LMR distance of inliers / NN radius
    pair_tolerance_m: 0.3                   # m, distance-compatibility tolerance
    min_pair_distance_m: 3.0                # m, detection pairs closer than this are not sampled
    tangent_tolerance_rad: 0.15             # rad, added to θ_max in the tangent test
    association_max_angle_rad: 0.5          # rad, a detection point matches map points whose tangent is this close to its own (pi/2: any, as in the paper)
    max_hypotheses: 400                     # hypotheses scored per frame (hard bound)
    map_pairs_per_sample: 6                 # map pairs tried per sampled detection pair
    max_candidates_per_point: 256           # map candidates kept per detection point
    score_points: 64                        # detection points in the scoring subset
    stop_confidence: 0.99999                # adaptive stop: sampling ends once a right hypothesis was scored with this confidence; 0: always max_hypotheses (the paper's fixed count)
    stop_min_pairs: 16                      # map pairs drawn (scored or outside the search area) before the adaptive stop may end the search
    refit_iterations: 4                     # Gauss-Newton iterations of the least-squares refit
    time_budget_ms: 0.0                     # ms, sampling stops after this; 0: no wall-clock limit (results independent of load; max_hypotheses is the bound)

  # CovarianceConfig (paper Sec. V, Eqs. 9-12)
  covariance:
    enabled: true                           # false: every landmark gets fixed_sigma_m
    window_frames: 10                       # frames, W of Eq. 9
    min_samples: 3                          # corrections needed before Ψ is used
    floor_sigma_xy_m: 0.03                  # m, floor of the x / y standard deviation
    floor_sigma_yaw_rad: 0.003              # rad, floor of the yaw standard deviation
    initial_sigma_xy_m: 0.5                 # m, used while the window fills
    initial_sigma_yaw_rad: 0.02             # rad, used while the window fills
    detection_sigma_m: 0.05                 # m, detector point noise added to Σ_ik
    fixed_sigma_m: 0.10                     # m, landmark sigma when adjustment is disabled
    map_line_sigma_m: 0.08                  # m, offset across a short map marking (≤ the map's max_dash_length_m), in the published covariance only: one offset shared by all its landmarks in the window; 0: none

  # WindowGraphConfig (paper Eqs. 1-3)
  graph:
    window_frames: 10                       # frames, N
    odometry_sigma_translation_m: 0.10      # m, per-frame relative translation σ (ω_t = 1/σ²)
    odometry_sigma_translation_per_m: 0.005 # m/m, + σ per metre travelled
    odometry_sigma_yaw_rad: 0.001           # rad, per-frame relative yaw σ (ω_R = 1/(2σ²))
    initial_sigma_xy_m: 3.0                 # m, prior of the first frame at its odometry pose
    initial_sigma_yaw_rad: 0.02             # rad, prior of the first frame
    absolute_prior_sigma_xy_m: 75.0         # m, weak per-frame prior at the odometry pose
    absolute_prior_sigma_yaw_rad: 0.2       # rad, weak per-frame prior at the odometry yaw
    motion_prior_sigma_accel_mps2: 2.0      # m/s², motion-smoothness prior, forward; <= 0 disables it
    motion_prior_sigma_lateral_mps2: 0.5    # m/s², its sideways component; <= 0: the same as the forward
    nonholonomic_sigma_mps: 0.2             # m/s, sideways speed of a step between frames (a car does not slip sideways); <= 0 disables it
    nonholonomic_report_sigma_mps: 0.05     # m/s, the slip the car has, in the published covariance only (at most nonholonomic_sigma_mps; 0: none)
    point_to_line: true                     # Eq. 1 projected on the marking normal
    report_residual_scale: true             # published covariance (the sandwich H⁻¹ M H⁻¹): landmarks' noise = covariance times max(floor, median(r²) / 0.455) of the newest frame's line residuals
    report_residual_scale_floor: 0.25       # lowest factor of report_residual_scale
    max_landmarks_per_frame: 40             # associations kept per frame (uniform subsample)
    robust_loss: none                       # none | huber | dcs | gnc_tls | convex_relaxation (offline only)
    huber_delta_sigma: 2.0                  # whitened units, Huber threshold
    dcs_phi: 1.0                            # whitened squared units, DCS Φ
    gnc_noise_bound_sigma: 3.0              # whitened units, GNC-TLS c̄
    gnc_final_mu: 100.0                     # GNC-TLS μ where the schedule ends (then TLS itself)
    gnc_mu_factor: 1.4                      # μ ← μ · factor per outer iteration
    end_cauchy_scale_sigma: 3.0             # whitened units, Cauchy scale of marking-end landmarks (every preset); <= 0: none
    solver: dense_lm                        # dense_lm (ours: Levenberg-Marquardt on the window's dense normal equations, no allocation) | ceres (the previous solver)
    max_iterations: 6                       # solver iterations (steps tried) per solve
    max_solver_time_s: 0.0                  # s, time limit per solve; 0: none (max_iterations is the bound)

  # MarkingEndConfig: ends of paint (dashes, stop lines, lines at junction mouths) matched
  # to the map's free ends, point-to-point landmarks along the road (marking_ends.hpp)
  ends:
    enabled: true
    match_radius_m: 2.0                     # m, detected end to map end at the DC-SAC pose
    ambiguity_margin_m: 0.5                 # m, a second candidate this much farther: ambiguous, unused
    edge_margin_m: 1.0                      # m, ends this close to the frame's extent are view cuts
    min_polyline_length_m: 1.0              # m, shorter detection polylines give no ends
    min_direction_cos: 0.8                  # cos of the largest angle between outward directions
    max_per_frame: 32                       # end landmarks per frame, at most
    require_known_type: true                # detections of unknown type give no ends
    continuation_max_gap_m: 15.0            # m, farthest end facing another across a gap on its line
    continuation_lateral_m: 0.3             # m, largest offset of that end from the line
    gap_tolerance_m: 0.5                    # m, |map gap - detected gap| for a facing pair to be used
    position_sigma_m: 0.10                  # m, how far a matched end may lie from where the map draws it (each axis); in the published covariance one offset of the end shared by all its landmarks in the window

  # RelocalizationConfig: a confident DC-SAC jump moves the whole window
  relocalization:
    enabled: true
    jump_translation_m: 0.5                 # m, |ΔT*| translation that counts as a jump
    jump_yaw_rad: 0.02                      # rad, |ΔT*| yaw that counts as a jump
    min_search_fraction: 0.5                # min(1, S_i/S_min) needed: informative scene
    min_inlier_ratio: 0.5                   # inliers / detection points for a confident jump
    min_history_points: 20                  # stacked points of the recent frames that must fit better after the jump (fewer: no test; 0: never tested)

  # DetectionHistoryConfig: the multi-frame submap (detection_history.hpp)
  history:
    window_s: 3.0                           # s, frames older than this are dropped
    max_travel_m: 60.0                      # m, ... and frames farther back along the track
    max_frames: 40                          # frames kept at most
    points_per_frame: 24                    # DA-LMR points kept per frame
    max_prior_step_m: 8.0                   # m, a larger prior step between frames clears it
    max_prior_step_yaw_rad: 0.15            # rad, likewise in yaw
    multi_frame_association: true           # sparse frames run DC-SAC over the stacked submap
    sparse_below_points: 30                 # DA-LMR points below which a frame is sparse
    max_submap_points: 200                  # stacked points DC-SAC sees, at most

  # ReacquisitionConfig: wide, ambiguity-tested search while INITIALIZING, DEGRADED or
  # LOST (reacquisition.hpp)
  reacquisition:
    enabled: true
    period_frames: 2                        # one attempt per this many frames in doubt
    min_frames: 1                           # frames (this one included) needed before an attempt
    min_points: 40                          # stacked points needed
    max_points: 120                         # stacked points scored
    initial_extent_m: 6.0                   # m, search half-width when the doubt starts
    growth_m_per_s: 3.0                     # m/s, widening per second in doubt
    max_extent_m: 12.0                      # m, cap (and the width while INITIALIZING)
    yaw_extent_rad: 0.25                    # rad, yaw searched (±)
    coarse_step_m: 0.5                      # m, translation grid of the scan
    max_yaw_step_rad: 0.02                  # rad, yaw grid at most
    max_hypotheses: 80000                   # lattice coarsened to stay below
    max_seeds: 600                          # level-1 hypotheses refined on the lattice
    inlier_radius_m: 0.5                    # m, τ of the coarse score
    fine_step_m: 0.1                        # m, grid of the refinement
    fine_inlier_m: 0.3                      # m, τ of the refinement
    field_cell_m: 0.2                       # m, distance-field cell
    min_matched_fraction: 0.4               # 1 - best score at least
    ambiguity_margin: 0.08                  # hypotheses within this score of the best tie
    distinct_m: 1.5                         # m, tied hypotheses this far apart: ambiguous
    ridge_max_angle_rad: 0.35               # rad, tied hypotheses in a line are an along-track ridge only within this of the heading (across: ambiguous)

  # StateConfig: INITIALIZING / TRACKING / DEGRADED / LOST (tracking_state.hpp);
  # INITIALIZING and DEGRADED search the full area Φ, LOST Φ · lost_search_scale
  state:
    min_inliers: 15                         # associations that always make a good frame
    min_inlier_ratio: 0.4                   # ... or this share of the frame's detection points
    min_inliers_floor: 6                    # ... but never fewer associations than this
    init_frames: 5                          # good frames before TRACKING (no re-acquisition)
    init_requires_reacquisition: true       # the start is confirmed by a re-acquisition
    init_fallback_frames: 50                # ... or after this many good frames
    degrade_after_frames: 5                 # consecutive bad frames -> DEGRADED (full Φ)
    lost_after_frames: 30                   # consecutive bad frames -> LOST (Φ widened)
    recover_after_frames: 3                 # consecutive good frames -> TRACKING
    lost_search_scale: 1.0                  # Φ multiplier while LOST (1: the wider search is re-acquisition's)
    warm_start_frames: 3                    # frames, after a fleet warm start each re-acquires (until accepted) over ...
    warm_start_search_scale: 0.4            # ... Φ times this (±2 m: the handover's drift, not a dash period); re-acquisition off: the search box

  # InputConfig: validation and caps of each frame
  input:
    max_points_per_polyline: 500            # DA-LMR points kept per detection polyline
    max_points_per_frame: 2000              # DA-LMR points kept per frame
    max_polylines_per_frame: 200            # polylines beyond are ignored
    max_detection_range_m: 80.0             # m, farther detection points are dropped
    max_abs_coordinate_m: 1.0e7             # m, |prior x| or |prior y| above: frame skipped
    max_prior_jump_m: 100.0                 # m, prior moved more since the last frame: skipped ...
    prior_jump_restart_frames: 3            # ... unless it stays: this many in a row restart the track there
    min_segment_m: 0.01                     # m, closer consecutive detection points: duplicates
    local_map_max_radius_m: 120.0           # m, cap of the local-map query radius
    use_marking_type: true                  # false: detection types treated as Unknown
