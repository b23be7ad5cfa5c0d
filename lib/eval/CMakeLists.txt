# lanegeo_eval: trajectory errors (ATE, RPE, coverage), the paper's result tables
# (console, Markdown, JSON), SVG plots, prior interpolation and the offline runner.
add_library(lanegeo_eval
  src/pose_interpolation.cpp
  src/trajectory_errors.cpp
  src/results_table.cpp
  src/trajectory_svg.cpp
  src/rpe_entropy_svg.cpp
)
target_include_directories(lanegeo_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lanegeo_eval
  PUBLIC lanegeo_core
  PRIVATE nlohmann_json::nlohmann_json)
lanegeo_target_warnings(lanegeo_eval)
