# lanegeo_sim: procedural road networks and realistic drives (ground truth, biased odometry,
# noisy detections) over any lane map. No file I/O: the CLI writes the datasets.
add_library(lanegeo_sim
  src/rng.cpp
  src/gauss_markov.cpp
  src/polyline_ops.cpp
  src/network_builder.cpp
  src/network_layouts.cpp
  src/network_generator.cpp
  src/lane_graph.cpp
  src/route_planner.cpp
  src/trajectory.cpp
  src/odometry_model.cpp
  src/detection_model.cpp
  src/false_positives.cpp
  src/detector_envelope.cpp
  src/noise_profiles.cpp
  src/map_digitising.cpp
  src/drive_simulator.cpp
  src/map_drive.cpp
  src/scenarios.cpp
)
# The simulator is the judge of the method: it uses only the shared header-only types of
# lib/core (Pose2, MapMarking, ...) and lib/io (MapData, Lane, DetectionFrame) and deliberately
# does not link the compiled method (lanegeo_core's sources) or the file readers.
target_include_directories(lanegeo_sim
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
         ${CMAKE_CURRENT_SOURCE_DIR}/../core/include
         ${CMAKE_CURRENT_SOURCE_DIR}/../io/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(lanegeo_sim PUBLIC Eigen3::Eigen)
lanegeo_target_warnings(lanegeo_sim)

if(LANEGEO_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_sim bench/bench_sim.cpp)
  target_link_libraries(bench_sim PRIVATE lanegeo_sim benchmark::benchmark)
  lanegeo_target_warnings(bench_sim)
endif()
