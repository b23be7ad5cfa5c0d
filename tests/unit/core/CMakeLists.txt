# Unit tests of lanegeo_core: one file per component, deterministic seeds.
set(core_tests random se2 polyline pseudo_entropy lane_map marking_ends dc_sac dc_sac_stop covariance residuals line_set_residual window_graph window_graph_dense
    localizer_config localizer localizer_tracking tracking_state reacquisition
    warm_start reinitialise localizer_allocations)
foreach(t ${core_tests})
  lanegeo_add_gtest(NAME core_${t}_test SOURCES ${t}_test.cpp LIBS lanegeo_core LABELS unit)
endforeach()

# The window's normal equations are internal to lanegeo_core (lib/core/src).
lanegeo_add_gtest(NAME core_window_normal_equations_test SOURCES window_normal_equations_test.cpp
                  LIBS lanegeo_core LABELS unit)
target_include_directories(core_window_normal_equations_test PRIVATE ${PROJECT_SOURCE_DIR}/lib/core/src)

# The counting allocation functions (tests/common/counting_new.hpp) of the allocation tests.
foreach(t window_graph_dense localizer_allocations)
  target_include_directories(core_${t}_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
endforeach()
