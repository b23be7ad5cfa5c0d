# Benchmarks and developer tools of lanegeo_core (Google Benchmark; not timed tests).
find_package(benchmark REQUIRED)

# Tuning tool: every preset over a simulated scenario, ATE / RPE / time per frame.
if(TARGET lanegeo_sim)
  add_executable(lanegeo_tune_presets tune_presets.cpp)
  target_link_libraries(lanegeo_tune_presets PRIVATE lanegeo_core lanegeo_relax lanegeo_sim)
  lanegeo_target_warnings(lanegeo_tune_presets)
endif()

# lanegeo_bench_io: map loading time and peak memory (Karlsruhe map, generated 1000 km map).
if(TARGET lanegeo_io)
  add_executable(lanegeo_bench_io bench_io.cpp)
  target_link_libraries(lanegeo_bench_io PRIVATE lanegeo_io benchmark::benchmark)
  target_compile_definitions(lanegeo_bench_io PRIVATE LANEGEO_BENCH_DATA_DIR="${LANEGEO_DATA_DIR}")
  lanegeo_target_warnings(lanegeo_bench_io)
endif()

# lanegeo_bench_core: per-frame time of every preset on the simulated town + rural drive,
# DC-SAC at full Φ, and the 10 km vs 1000 km map-size ratio (Release; not a timed test).
if(TARGET lanegeo_sim)
  add_executable(lanegeo_bench_core bench_core.cpp bench_drives.cpp alloc_counter.cpp)
  target_link_libraries(lanegeo_bench_core PRIVATE lanegeo_core lanegeo_sim benchmark::benchmark)
  target_include_directories(lanegeo_bench_core PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
  lanegeo_target_warnings(lanegeo_bench_core)
endif()
