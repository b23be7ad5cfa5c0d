# libFuzzer targets (LANEGEO_FUZZ=ON, clang; README.md, "Fuzzing and sanitizers"): one per
# reader of untrusted bytes. Built into build-fuzz/bin/ by `make fuzz` (target
# lanegeo_fuzzers); run by run-fuzzers.sh with the seeds of corpus/<target>/ and the
# dictionaries of dict/.
set(LANEGEO_FUZZ_TARGETS "")

function(lanegeo_add_fuzzer name)
  cmake_parse_arguments(F "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  lanegeo_target_warnings(${name})
  set(LANEGEO_FUZZ_TARGETS ${LANEGEO_FUZZ_TARGETS} ${name} PARENT_SCOPE)
endfunction()

lanegeo_add_fuzzer(fuzz_osm_map LIBS lanegeo_io)
lanegeo_add_fuzzer(fuzz_geojson_map LIBS lanegeo_io)
lanegeo_add_fuzzer(fuzz_dataset_yaml LIBS lanegeo_io)
lanegeo_add_fuzzer(fuzz_detections_jsonl LIBS lanegeo_io)
lanegeo_add_fuzzer(fuzz_tum LIBS lanegeo_io)
lanegeo_add_fuzzer(fuzz_service_config LIBS lanegeo_service)
lanegeo_add_fuzzer(fuzz_cdr_odometry LIBS lanegeo_service)
lanegeo_add_fuzzer(fuzz_cdr_lane_markings LIBS lanegeo_dds)
lanegeo_add_fuzzer(fuzz_cdr_load_map_request LIBS lanegeo_service)
lanegeo_add_fuzzer(fuzz_map_path_policy LIBS lanegeo_service)
# The request conversion of the service's DDS nodes is private to lanegeo_service.
target_include_directories(fuzz_cdr_load_map_request PRIVATE ${PROJECT_SOURCE_DIR}/service/src)

add_custom_target(lanegeo_fuzzers DEPENDS ${LANEGEO_FUZZ_TARGETS})

# Seeds made at run time (CDR samples, the shared maps as GeoJSON): not a fuzzer.
add_executable(lanegeo-fuzz-seeds fuzz_seeds.cpp)
target_link_libraries(lanegeo-fuzz-seeds PRIVATE lanegeo_io lanegeo_dds)
lanegeo_target_warnings(lanegeo-fuzz-seeds)
add_dependencies(lanegeo_fuzzers lanegeo-fuzz-seeds)
