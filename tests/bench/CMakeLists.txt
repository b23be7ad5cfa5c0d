# Benchmarks and developer tools of lanegeo_core (Google Benchmark; not timed tests).
find_package(benchmark REQUIRED)

# Tuning tool: every preset over a simulated scenario, ATE / RPE / time per frame.
add_executable(lanegeo_tune_presets tune_presets.cpp)
target_link_libraries(lanegeo_tune_presets PRIVATE lanegeo_core lanegeo_sim)
lanegeo_target_warnings(lanegeo_tune_presets)

# lanegeo_bench_io: map loading time and peak memory (Karlsruhe map, generated 1000 km map).
if(TARGET lanegeo_io)
  add_executable(lanegeo_bench_io bench_io.cpp)
  target_link_libraries(lanegeo_bench_io PRIVATE lanegeo_io benchmark::benchmark)
  target_compile_definitions(lanegeo_bench_io PRIVATE LANEGEO_BENCH_DATA_DIR="${LANEGEO_DATA_DIR}")
  lanegeo_target_warnings(lanegeo_bench_io)
endif()
