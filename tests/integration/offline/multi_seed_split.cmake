# Which multi-seed checks today's method meets: measured 2026-12-16 (seeds 1-10, wall-clock
# safety nets lifted, deterministic; the table in the README). They run in `make test`
# (multi_seed_regression); every other check is a target (multi_seed_regression_targets,
# label `targets`, `make test-targets`). A check moves here when the method meets it; its
# bound never changes. A check of the other map style is skipped wherever it is listed.
# Close to their bounds (re-measure after a change of the method): AerialAteMedian/
# urban_aerial 0.100 m (<= 0.10), EllipseShareMedian/town_rural_hd 0.990 (<= 0.99),
# AerialRpeMedian/town_rural_aerial 0.058 m (<= 0.06).
set(multi_seed_met_list
  "*AerialAteMedian/urban_aerial"
  "*AerialRpeEverySeed/urban_aerial"
  "*AerialRpeMedian/rural_aerial"
  "*AerialRpeMedian/town_rural_aerial"
  "*AerialRpeMedian/urban_aerial"
  "*CoverageEverySeed/*"
  "*EllipseShareMedian/town_rural_hd"
  "*EllipseShareMedian/urban_hd"
  "*HdLateralEverySeed/urban_hd"
  "*HdLateralMedian/rural_hd"
  "*HdLateralMedian/town_rural_hd"
  "*HdLateralMedian/urban_hd"
  "*HdLongitudinalEverySeed/urban_hd"
  "*HdLongitudinalMedian/rural_hd"
  "*HdLongitudinalMedian/town_rural_hd"
  "*HdLongitudinalMedian/urban_hd"
  "*HdNoWrongLaneEverySeed/urban_hd"
  "*HdNoWrongLaneMedian/rural_hd"
  "*HdNoWrongLaneMedian/town_rural_hd"
  "*HdNoWrongLaneMedian/urban_hd"
  "*NoAddedJitterEverySeed/*"
  "*NoAddedJitterMedian/*")
list(JOIN multi_seed_met_list ":" multi_seed_met)
set(multi_seed_unmet "*-${multi_seed_met}")
