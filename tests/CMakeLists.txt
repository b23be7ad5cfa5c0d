add_subdirectory(unit)
add_subdirectory(integration)
# Interop of lanegeo-service with Eclipse Cyclone DDS (needs the service tests' support).
if(TARGET lanegeo_service_test_support AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/interop/CMakeLists.txt)
  add_subdirectory(interop)
endif()
if(LANEGEO_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
