# lanegeo_dds: the DDS edge (participant and QoS helpers, msg <-> core conversion), linked
# by the service and by the DDS clients. Only service/ and clients/ see Fast DDS.
add_library(lanegeo_dds STATIC
  dds/src/participant.cpp
  dds/src/convert.cpp
  dds/src/topics.cpp
  dds/src/ros_names.cpp
  dds/src/fleet_convert.cpp
  dds/src/wire_faults.cpp
)
target_include_directories(lanegeo_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/dds/include)
# Samples convert to core types only (core::DetectionFrame, core::yawFromQuaternion): no
# lanegeo_io here.
target_link_libraries(lanegeo_dds PUBLIC lanegeo_msgs_idl lanegeo_core fastrtps fastcdr)
target_compile_definitions(lanegeo_dds PRIVATE
  LANEGEO_SOURCE_PROFILE="${PROJECT_SOURCE_DIR}/config/fastdds/loopback.xml")
lanegeo_target_warnings(lanegeo_dds)

# lanegeo_service: the real-time loop (odometry buffer, frame queue, map store, worker,
# load_map server, diagnostics) around the Localizer, and its DDS node.
add_library(lanegeo_service STATIC
  src/service_config.cpp
  src/topic_names.cpp
  src/odometry_buffer.cpp
  src/frame_queue.cpp
  src/map_store.cpp
  src/map_requests.cpp
  src/load_map_admission.cpp
  src/service_stats.cpp
  src/status_report.cpp
  src/markers.cpp
  src/vehicle_session.cpp
  src/session_scheduler.cpp
  src/report_msgs.cpp
  src/marker_msgs.cpp
  src/service_node.cpp
  src/localization_service.cpp
  src/fleet_node.cpp
  src/fleet_service.cpp
  src/rendezvous.cpp
  src/shard_membership.cpp
  src/fleet_shards.cpp
  src/fleet_status.cpp
  src/shard_channel.cpp
)
target_include_directories(lanegeo_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# lanegeo_io for the map loaders and the config reader. Prior interpolation is core's
# (lanegeo/core/prior_interpolation.hpp): the offline evaluation library is not linked.
target_link_libraries(lanegeo_service PUBLIC lanegeo_dds lanegeo_core lanegeo_io
                                      PRIVATE yaml-cpp)
lanegeo_target_warnings(lanegeo_service)

add_executable(lanegeo-service src/main.cpp)
target_link_libraries(lanegeo-service PRIVATE lanegeo_service CLI11::CLI11)
lanegeo_target_warnings(lanegeo-service)
