# Which multi-seed checks today's method meets (filled in from a measured run; see the
# README). Everything else is a target: multi_seed_regression_targets, label `targets`.
set(multi_seed_met "*CoverageEverySeed*")
set(multi_seed_unmet "*-*CoverageEverySeed*")
