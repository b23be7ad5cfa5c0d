# Benchmarks and developer tools (Google Benchmark; not timed tests).
find_package(benchmark REQUIRED)

# lanegeo_bench_io: map loading time and peak memory (Karlsruhe map, generated 1000 km map).
add_executable(lanegeo_bench_io bench_io.cpp)
target_link_libraries(lanegeo_bench_io PRIVATE lanegeo_io benchmark::benchmark)
target_compile_definitions(lanegeo_bench_io PRIVATE LANEGEO_BENCH_DATA_DIR="${LANEGEO_DATA_DIR}")
lanegeo_target_warnings(lanegeo_bench_io)
