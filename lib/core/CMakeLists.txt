# lanegeo_core: the method. Eigen and Ceres only: no DDS, no file I/O, no printing.
add_library(lanegeo_core
  src/covariance.cpp
  src/da_lmr.cpp
  src/dc_sac.cpp
  src/dc_sac_association.cpp
  src/estimate.cpp
  src/lane_map.cpp
  src/local_map.cpp
  src/marking_ends.cpp
  src/localizer.cpp
  src/localizer_detections.cpp
  src/localizer_steps.cpp
  src/localizer_warm_start.cpp
  src/initial_pose.cpp
  src/tracking_state.cpp
  src/detection_history.cpp
  src/distance_field.cpp
  src/reacquisition.cpp
  src/localizer_config.cpp
  src/polyline.cpp
  src/pseudo_entropy.cpp
  src/line_set_residual.cpp
  src/residuals.cpp
  src/search_area.cpp
  src/window_graph.cpp
  src/window_graph_dense.cpp
  src/window_graph_problem.cpp
  src/window_graph_robust.cpp
  src/window_normal_equations.cpp)
target_include_directories(lanegeo_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lanegeo_core PUBLIC Eigen3::Eigen Ceres::ceres PRIVATE nanoflann::nanoflann)
set_target_properties(lanegeo_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
lanegeo_target_warnings(lanegeo_core)
