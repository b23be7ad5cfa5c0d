# Which multi-seed checks today's method meets: measured 2026-12-16 with re-acquisition and
# the merged core changes (seeds 1-10, no wall-clock limits, deterministic; the table in the
# README). Moved out then: HdLongitudinalMedian/rural_hd (ratio 1.004 > 1) and
# EllipseShareMedian/town_rural_hd (0.997 > 0.99); moved in: AerialRpeEverySeed on rural
# and town-rural (max 0.049 / 0.054 m), HdNoWrongLaneEverySeed on rural and town-rural
# (longest 0.8 / 0.4 s). They run in `make test`
# (multi_seed_regression); every other check is a target (multi_seed_regression_targets,
# label `targets`, `make test-targets`). A check moves here when the method meets it; its
# bound never changes. A check of the other map style is skipped wherever it is listed.
# Close to their bounds (re-measure after a change of the method): HdNoWrongLaneEverySeed/
# rural_hd 0.8 s (<= 1 s), AerialRpeEverySeed/town_rural_aerial 0.054 m (<= 0.06).
set(multi_seed_met_list
  "*AerialAteMedian/urban_aerial"
  "*AerialRpeEverySeed/rural_aerial"
  "*AerialRpeEverySeed/town_rural_aerial"
  "*AerialRpeEverySeed/urban_aerial"
  "*AerialRpeMedian/rural_aerial"
  "*AerialRpeMedian/town_rural_aerial"
  "*AerialRpeMedian/urban_aerial"
  "*CoverageEverySeed/*"
  "*EllipseShareMedian/urban_hd"
  "*HdLateralEverySeed/urban_hd"
  "*HdLateralMedian/rural_hd"
  "*HdLateralMedian/town_rural_hd"
  "*HdLateralMedian/urban_hd"
  "*HdLongitudinalEverySeed/urban_hd"
  "*HdLongitudinalMedian/town_rural_hd"
  "*HdLongitudinalMedian/urban_hd"
  "*HdNoWrongLaneEverySeed/rural_hd"
  "*HdNoWrongLaneEverySeed/town_rural_hd"
  "*HdNoWrongLaneEverySeed/urban_hd"
  "*HdNoWrongLaneMedian/rural_hd"
  "*HdNoWrongLaneMedian/town_rural_hd"
  "*HdNoWrongLaneMedian/urban_hd"
  "*NoAddedJitterEverySeed/*"
  "*NoAddedJitterMedian/*")
list(JOIN multi_seed_met_list ":" multi_seed_met)
set(multi_seed_unmet "*-${multi_seed_met}")
