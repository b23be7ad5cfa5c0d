# Which multi-seed checks today's method meets: measured 2026-12-16 (evening) after the
# tangent test of the association and the marking ends' share of the published covariance
# (seeds 1-10, no wall-clock limits, deterministic; the table in the README). Moved in then:
# EllipseShareMedian on urban, rural and town-rural aerial (0.930 / 0.973 / 0.978) and on
# the slow Karlsruhe HD drive (0.972), LostAtMost5sEverySeed everywhere but the slow
# Karlsruhe aerial drive (seed 2: 5.3 s), the Karlsruhe drives' jitter, coverage and HD
# longitudinal checks. Nothing moved out. 2026-12-17, DC-SAC's adaptive stop: moved in
# EllipseShareEverySeed/town_rural_aerial (0.953-0.983); nothing moved out. 2026-12-22 (later), the
# motion prior split (forward 2 m/s², sideways 0.5 m/s²) and LOST searching Φ: moved in
# EllipseShareEverySeed/urban_aerial (0.904-0.983), HdLateralEverySeed/rural_hd and
# town_rural_hd (worst seeds 0.015 m, were 0.135 / 0.052), HdLongitudinalMedian/rural_hd;
# nothing moved out. 2026-12-22 (session 13), the non-holonomic prior, relocalisation
# checked on the history, state.min_inlier_ratio 0.4 and the ridge along the road: moved in
# AerialRpeMedian and AerialRpeEverySeed/karlsruhe_slow_aerial (0.049, worst 0.059 m),
# HdNoWrongLaneMedian/karlsruhe_slow_hd (0.7 s), LostAtMost5sEverySeed/karlsruhe_slow_aerial
# (worst 3.5 s, was 5.4); moved out: EllipseShareEverySeed/town_rural_aerial (seed 7:
# 0.994) and EllipseShareMedian/rural_aerial (0.991): over-cautious by a few frames.
# Then the aerial maps digitised by their clicked ends (sim/map_digitising.hpp) and the
# short markings' map error in the published covariance (covariance.map_line_sigma_m
# 0.06, graph.report_residual_scale): moved in EllipseShareEverySeed on karlsruhe_slow,
# rural and town_rural aerial (0.908-0.954, 0.904-0.988, 0.931-0.975) and EllipseShareMedian
# on karlsruhe_slow and rural aerial (0.924, 0.946); moved out AerialRpeEverySeed/
# karlsruhe_slow_aerial (seed 3: 0.061 m). Then the published covariance as the sandwich
# H⁻¹ M H⁻¹ with shared map offsets (graph.report_residual_scale_floor 0.25,
# nonholonomic_report_sigma_mps 0.05, covariance.map_line_sigma_m 0.08): moved in
# EllipseShareMedian on rural and town_rural HD (0.989, 0.983); nothing moved out.
# They run in `make test`
# (multi_seed_regression); every other check is a target (multi_seed_regression_targets,
# label `targets`, `make test-targets`). A check moves here when the method meets it; its
# bound never changes. A check of the other map style is skipped wherever it is listed.
# Close to their bounds (re-measure after a change of the method): HdNoWrongLaneEverySeed/
# rural_hd 0.8 s (<= 1 s), AerialRpeEverySeed/town_rural_aerial 0.055 m (<= 0.06),
# LostAtMost5sEverySeed/karlsruhe_slow_hd 4.1 s (<= 5 s), EllipseShareMedian/
# town_rural_aerial 0.978 and karlsruhe_slow_hd 0.972 (<= 0.99); since 2026-12-22 (later):
# EllipseShareMedian/rural_aerial 0.988 (<= 0.99), HdLongitudinalMedian/rural_hd (median
# 1.404 m against the odometry's 1.383 m, the per-seed ratio's median just <= 1),
# AerialRpeEverySeed/town_rural_aerial 0.056 m; since the sandwich: EllipseShareMedian/
# rural_hd 0.989 (<= 0.99; held out 0.992), EllipseShareEverySeed/rural_aerial 0.908
# (>= 0.90) and karlsruhe_slow_aerial 0.901-0.981.
set(multi_seed_met_list
  "*AerialAteMedian/urban_aerial"
  "*AerialRpeEverySeed/rural_aerial"
  "*AerialRpeEverySeed/town_rural_aerial"
  "*AerialRpeEverySeed/urban_aerial"
  "*AerialRpeMedian/karlsruhe_slow_aerial"
  "*AerialRpeMedian/rural_aerial"
  "*AerialRpeMedian/town_rural_aerial"
  "*AerialRpeMedian/urban_aerial"
  "*CoverageEverySeed/*"
  "*EllipseShareEverySeed/karlsruhe_slow_aerial"
  "*EllipseShareEverySeed/rural_aerial"
  "*EllipseShareEverySeed/town_rural_aerial"
  "*EllipseShareEverySeed/urban_aerial"
  "*EllipseShareMedian/karlsruhe_slow_aerial"
  "*EllipseShareMedian/karlsruhe_slow_hd"
  "*EllipseShareMedian/rural_aerial"
  "*EllipseShareMedian/rural_hd"
  "*EllipseShareMedian/town_rural_aerial"
  "*EllipseShareMedian/town_rural_hd"
  "*EllipseShareMedian/urban_aerial"
  "*EllipseShareMedian/urban_hd"
  "*HdLateralEverySeed/rural_hd"
  "*HdLateralEverySeed/town_rural_hd"
  "*HdLateralEverySeed/urban_hd"
  "*HdLateralMedian/rural_hd"
  "*HdLateralMedian/town_rural_hd"
  "*HdLateralMedian/urban_hd"
  "*HdLongitudinalEverySeed/karlsruhe_slow_hd"
  "*HdLongitudinalEverySeed/urban_hd"
  "*HdLongitudinalMedian/karlsruhe_slow_hd"
  "*HdLongitudinalMedian/rural_hd"
  "*HdLongitudinalMedian/town_rural_hd"
  "*HdLongitudinalMedian/urban_hd"
  "*HdNoWrongLaneEverySeed/rural_hd"
  "*HdNoWrongLaneEverySeed/town_rural_hd"
  "*HdNoWrongLaneEverySeed/urban_hd"
  "*HdNoWrongLaneMedian/karlsruhe_slow_hd"
  "*HdNoWrongLaneMedian/rural_hd"
  "*HdNoWrongLaneMedian/town_rural_hd"
  "*HdNoWrongLaneMedian/urban_hd"
  "*LostAtMost5sEverySeed/karlsruhe_slow_aerial"
  "*LostAtMost5sEverySeed/karlsruhe_slow_hd"
  "*LostAtMost5sEverySeed/rural_aerial"
  "*LostAtMost5sEverySeed/rural_hd"
  "*LostAtMost5sEverySeed/town_rural_aerial"
  "*LostAtMost5sEverySeed/town_rural_hd"
  "*LostAtMost5sEverySeed/urban_aerial"
  "*LostAtMost5sEverySeed/urban_hd"
  "*NoAddedJitterEverySeed/*"
  "*NoAddedJitterMedian/*")
list(JOIN multi_seed_met_list ":" multi_seed_met)
set(multi_seed_unmet "*-${multi_seed_met}")
