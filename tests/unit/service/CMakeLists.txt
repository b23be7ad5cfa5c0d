# The service's real-time pieces without a network (the DDS node is tested in
# tests/integration/service).
if(NOT LANEGEO_WITH_DDS)
  return()
endif()
foreach(t odometry_buffer frame_queue map_store status_report service_config session_scheduler
          load_map_admission
          rendezvous topic_names)
  lanegeo_add_gtest(NAME test_service_${t} SOURCES test_${t}.cpp LIBS lanegeo_service LABELS unit)
endforeach()
# The real-time loop and the fleet service against fake edges (fake_edge.hpp): simulated
# drives, no DDS.
foreach(t service_loop fleet_service fleet_shards markers)
  lanegeo_add_gtest(NAME test_${t} SOURCES test_${t}.cpp LIBS lanegeo_service lanegeo_sim LABELS unit)
endforeach()
