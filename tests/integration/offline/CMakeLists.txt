# The accuracy targets of issue 4, held on fixed-seed simulated drives (a few minutes on
# 2 cores); the bounds are the issue's, unchanged. One executable with two checks per
# drive (FullMethodMeetsTheTargets; EveryBaselineCoversTheDrive: the baselines run, like for
# like, and are reported, not required to lose — issue 14), run as two CTest entries:
#   offline_regression_scenarios  what is met: both checks on town-rural, urban and rural;
#                                 in `make test`
#   offline_regression_real_maps  what is not met (label `targets`, `make test-targets`):
#                                 both checks on the shared Lanelet2 maps (Karlsruhe, A9:
#                                 their dashed lines are drawn whole, so nothing along the
#                                 road is observed between junctions)
lanegeo_add_gtest(NAME offline_regression_test
  SOURCES test_offline_regression.cpp
  LIBS lanegeo_eval lanegeo_sim lanegeo_io
  LABELS integration slow
  BUILD_ONLY)
add_test(NAME offline_regression_scenarios COMMAND offline_regression_test
  --gtest_filter=*/town_rural:*/urban:*/rural)
add_test(NAME offline_regression_real_maps COMMAND offline_regression_test
  --gtest_filter=*/karlsruhe:*/a9_motorway)
# TIMEOUT is a hang guard, not a target: 360-390 s alone before the like-for-like baselines
# (which now re-acquire, as the full method does); over 900 s at load 10.
lanegeo_scaled_timeout(timeout_1500 1500)
lanegeo_scaled_timeout(timeout_900 900)
set_tests_properties(offline_regression_scenarios PROPERTIES
  LABELS "integration;slow" TIMEOUT ${timeout_1500} ENVIRONMENT "${offline_regression_test_TEST_ENVIRONMENT}")
set_tests_properties(offline_regression_real_maps PROPERTIES
  LABELS "integration;slow;targets" TIMEOUT ${timeout_900}
  ENVIRONMENT "${offline_regression_test_TEST_ENVIRONMENT}")

# Multi-seed regression of issue 10: the full method on the envelope noise, both map styles,
# seeds 1-10, drives cut to 0.35-2 km (test_multi_seed_regression.cpp). Median and every-seed
# checks; what today's method meets is in `make test` (multi_seed_regression), the rest
# under label `targets` (multi_seed_regression_targets); the split is a gtest filter
# (multi_seed_split.cmake). Each entry simulates and runs the drives it needs on 2 threads:
# 8 drives x 10 seeds (6 generated, 2 slow drives over the shared Karlsruhe map), about
# 8.5 min of CPU, 4.5 min wall for all checks on a quiet 2-core machine.
lanegeo_add_gtest(NAME multi_seed_regression_test
  SOURCES test_multi_seed_regression.cpp multi_seed_runs.cpp
  LIBS lanegeo_eval lanegeo_sim lanegeo_io
  LABELS integration slow
  BUILD_ONLY)
include(multi_seed_split.cmake)
add_test(NAME multi_seed_regression COMMAND multi_seed_regression_test
  --gtest_filter=${multi_seed_met})
add_test(NAME multi_seed_regression_targets COMMAND multi_seed_regression_test
  --gtest_filter=${multi_seed_unmet})
lanegeo_scaled_timeout(timeout_1200 1200)
lanegeo_scaled_timeout(timeout_1800 1800)
set_tests_properties(multi_seed_regression PROPERTIES
  LABELS "integration;slow" TIMEOUT ${timeout_1200}
  ENVIRONMENT "${multi_seed_regression_test_TEST_ENVIRONMENT}")
set_tests_properties(multi_seed_regression_targets PROPERTIES
  LABELS "integration;slow;targets" TIMEOUT ${timeout_1800}
  ENVIRONMENT "${multi_seed_regression_test_TEST_ENVIRONMENT}")
