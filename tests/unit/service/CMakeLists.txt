# The service's real-time pieces without a network (the DDS node is tested in
# tests/integration/service).
if(NOT LANEGEO_WITH_DDS)
  return()
endif()
foreach(t odometry_buffer frame_queue map_store status_report service_config)
  lanegeo_add_gtest(NAME test_service_${t} SOURCES test_${t}.cpp LIBS lanegeo_service LABELS unit)
endforeach()
