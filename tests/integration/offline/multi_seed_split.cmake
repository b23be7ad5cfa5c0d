# Which multi-seed checks today's method meets: measured 2026-12-16 on commit of this file
# (seeds 1-10, the tables in the README). They run in `make test` (multi_seed_regression);
# every other check is a target (multi_seed_regression_targets, label `targets`, `make
# test-targets`). A check moves here when the method meets it; its bound never changes.
# Skipped cases (a target of the other map style) may match either list.
set(multi_seed_met_list
  "*CoverageEverySeed/*"
  "*NoAddedJitterMedian/*"
  "*NoAddedJitterEverySeed/*"
  "*AerialRpeMedian/urban_aerial"
  "*HdLateralMedian/*"
  "*HdLateralEverySeed/urban_hd"
  "*HdNoWrongLaneMedian/*"
  "*HdNoWrongLaneEverySeed/urban_hd"
  "*HdLongitudinalMedian/urban_hd"
  "*HdLongitudinalMedian/town_rural_hd"
  "*HdLongitudinalEverySeed/urban_hd"
  "*EllipseShareMedian/urban_hd"
  "*EllipseShareMedian/rural_hd"
  "*EllipseShareMedian/town_rural_hd")
list(JOIN multi_seed_met_list ":" multi_seed_met)
set(multi_seed_unmet "*-${multi_seed_met}")
