# lanegeo_dds: the DDS edge (participant and QoS helpers, msg <-> core conversion), linked
# by the service and by the DDS clients. Only service/ and clients/ see Fast DDS.
add_library(lanegeo_dds STATIC
  dds/src/participant.cpp
  dds/src/convert.cpp
  dds/src/topics.cpp
)
target_include_directories(lanegeo_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/dds/include
                                              ${PROJECT_SOURCE_DIR}/lib/io/include)
target_link_libraries(lanegeo_dds PUBLIC lanegeo_msgs_idl lanegeo_core fastrtps fastcdr)
target_compile_definitions(lanegeo_dds PRIVATE
  LANEGEO_SOURCE_PROFILE="${PROJECT_SOURCE_DIR}/config/fastdds/loopback.xml")
lanegeo_target_warnings(lanegeo_dds)
