# Integration tests: real DDS on the loopback profile (dds/), the offline pipeline over
# simulated and real maps (offline/).
if(LANEGEO_WITH_DDS)
  add_subdirectory(dds)
  # lanegeo-service as a subprocess (issue 5).
  if(TARGET lanegeo-service AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/service/CMakeLists.txt)
    add_subdirectory(service)
  endif()
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/offline/CMakeLists.txt)
  add_subdirectory(offline)
endif()
