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
  src/drive_simulator.cpp
  src/scenarios.cpp
)
target_include_directories(lanegeo_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# lanegeo_io's map and detection types are header-only structs; link the target if it exists.
target_link_libraries(lanegeo_sim PUBLIC lanegeo_core)
if(TARGET lanegeo_io)
  target_link_libraries(lanegeo_sim PUBLIC lanegeo_io)
else()
  target_include_directories(lanegeo_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../io/include)
endif()
lanegeo_target_warnings(lanegeo_sim)

if(LANEGEO_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_sim bench/bench_sim.cpp)
  target_link_libraries(bench_sim PRIVATE lanegeo_sim benchmark::benchmark)
  lanegeo_target_warnings(bench_sim)
endif()
