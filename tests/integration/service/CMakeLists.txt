# lanegeo-service as a subprocess (build/bin/lanegeo-service, loopback profile, a domain
# per test process), driven by the `lanegeo` client commands and by direct DDS endpoints.
# Each test is bounded by its TIMEOUT; the service is stopped by PID with SIGTERM.
add_library(lanegeo_service_test_support STATIC service_test_support.cpp diagnostics_monitor.cpp)
target_include_directories(lanegeo_service_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lanegeo_service_test_support PUBLIC lanegeo_dds lanegeo_io)
lanegeo_target_warnings(lanegeo_service_test_support)

# The commands and the service must be built before these tests run.
set(service_test_deps lanegeo lanegeo-service)

lanegeo_add_gtest(NAME test_service_replay SOURCES test_service_replay.cpp
                  LIBS lanegeo_service_test_support LABELS integration TIMEOUT 300)
# SwapInTheMiddleOfAReplay replays at rate 1 and wants all 80 poses (label realtime).
lanegeo_add_gtest(NAME test_service_load_map SOURCES test_service_load_map.cpp
                  LIBS lanegeo_service_test_support LABELS integration TIMEOUT 200
                  REALTIME LoadMap.SwapInTheMiddleOfAReplay)
# Drive the service with the client's own DDS endpoints (compiled in from clients/src):
# bad samples, and (issue 12) detections before odometry, late / out-of-order odometry,
# 1 000 stale frames, clock jumps of +-1 h (one fixture, input_samples_fixture.hpp).
# KilledAndRestartedMidDriveTracksAgainWithin5sOfDrive drives at 10 Hz and wants 75 of 81
# poses before the kill and TRACKING within 5 s of drive after it (label realtime).
# ClockJumpsOfAnHourForwardAndBackTrackAgainWithin5s wants each of its first 60 frames' pose
# within 3 s of wall time (label realtime: under TSan at load 4, 59 of 60 in one of 3 runs).
set(test_service_bad_samples_realtime "")
set(test_service_timing_faults_realtime TimingFaults.KilledAndRestartedMidDriveTracksAgainWithin5sOfDrive
    TimingFaults.ClockJumpsOfAnHourForwardAndBackTrackAgainWithin5s)
foreach(t test_service_bad_samples test_service_timing_faults)
  lanegeo_add_gtest(NAME ${t} SOURCES ${t}.cpp
                            ${PROJECT_SOURCE_DIR}/clients/src/dds_client.cpp
                            ${PROJECT_SOURCE_DIR}/clients/src/dds_service_link.cpp
                    LIBS lanegeo_service_test_support LABELS integration TIMEOUT 300
                    REALTIME ${${t}_realtime})
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/clients/src)
  target_link_libraries(${t} PRIVATE CLI11::CLI11)
endforeach()
# lanegeo-service --fleet: several `lanegeo replay` vehicles against one process.
set(LANEGEO_FLEET_TEST_VEHICLES 20 CACHE STRING "Vehicles of the fleet integration test")
# Also reads lanegeo/fleet/status (the client's FleetStatusReader compiled in).
lanegeo_add_gtest(NAME test_fleet_replay
                  SOURCES test_fleet_replay.cpp ${PROJECT_SOURCE_DIR}/clients/src/fleet_status_reader.cpp
                  LIBS lanegeo_service_test_support LABELS integration TIMEOUT 300)
target_include_directories(test_fleet_replay PRIVATE ${PROJECT_SOURCE_DIR}/clients/src)
target_compile_definitions(test_fleet_replay PRIVATE
  LANEGEO_FLEET_TEST_VEHICLES=${LANEGEO_FLEET_TEST_VEHICLES})
# Two --fleet shards, six real-time `lanegeo replay` vehicles, a kill -9 of one shard (~25 s):
# the survivor takes the dead shard's vehicles over, warm. In `make test` since 2026-12-16
# (before, 6 of 19 runs passed; the causes and the fixes are in README.md, "Several shards").
# Label realtime (left out under sanitizers): its vehicles replay at 10 Hz and it wants most
# of their poses; the instrumented shards process a few frames per second in all.
lanegeo_add_gtest(NAME test_fleet_shards_failover SOURCES test_fleet_shards.cpp
                  LIBS lanegeo_service_test_support lanegeo_service LABELS integration realtime TIMEOUT 180)
# A discovery server on 127.0.0.1 (fast-discovery-server, Debian fastdds-tools) and the
# shipped discovery profiles; two shards, eight real-time vehicles, a third shard joins (~25 s).
# Label realtime, as test_fleet_shards_failover.
lanegeo_add_gtest(NAME test_fleet_join SOURCES test_fleet_join.cpp
                  LIBS lanegeo_service_test_support lanegeo_service LABELS integration realtime TIMEOUT 180)
# Issue 11, bad input per vehicle: a flooder (1000 frames/s), NaN poses and points, clocks
# 1 h off, thousands of namespaces announced, beside four good vehicles (~40 s). Label
# realtime (not yet run under sanitizers): its good vehicles replay at real time.
set(LANEGEO_FLEET_TEST_GHOSTS 2000 CACHE STRING "Namespaces announced by the fleet bad-input test")
lanegeo_add_gtest(NAME test_fleet_bad_input
                  SOURCES test_fleet_bad_input.cpp fleet_bad_vehicles.cpp
                          ${PROJECT_SOURCE_DIR}/clients/src/dds_client.cpp
                          ${PROJECT_SOURCE_DIR}/clients/src/dds_service_link.cpp
                  LIBS lanegeo_service_test_support LABELS integration realtime TIMEOUT 240)
target_include_directories(test_fleet_bad_input PRIVATE ${PROJECT_SOURCE_DIR}/clients/src)
target_link_libraries(test_fleet_bad_input PRIVATE CLI11::CLI11)
target_compile_definitions(test_fleet_bad_input PRIVATE LANEGEO_FLEET_TEST_GHOSTS=${LANEGEO_FLEET_TEST_GHOSTS})
# `lanegeo fleet-sim` (3 vehicles, 4 s at 10 Hz) against a spawned --fleet service: what it
# prints against what it records (~15 s). Label realtime (not yet run under sanitizers).
lanegeo_add_gtest(NAME test_fleet_sim SOURCES test_fleet_sim.cpp
                  LIBS lanegeo_service_test_support lanegeo_eval LABELS integration realtime TIMEOUT 180)
foreach(t test_service_replay test_service_load_map test_service_bad_samples test_service_timing_faults test_fleet_replay
          test_fleet_shards_failover test_fleet_join test_fleet_bad_input test_fleet_sim)
  add_dependencies(${t} ${service_test_deps})
endforeach()
# Issue 15: /tf, initialpose and topic remapping over DDS (endpoints of its own, the client's
# inbox and conversions compiled in from clients/src).
lanegeo_add_gtest(NAME test_service_ros_interface
                  SOURCES test_service_ros_interface.cpp ${PROJECT_SOURCE_DIR}/clients/src/dds_client.cpp
                  LIBS lanegeo_service_test_support LABELS integration TIMEOUT 200)
target_include_directories(test_service_ros_interface PRIVATE ${PROJECT_SOURCE_DIR}/clients/src)
target_link_libraries(test_service_ros_interface PRIVATE CLI11::CLI11)
add_dependencies(test_service_ros_interface ${service_test_deps})
# Issue 15: lanegeo/markers (visualization_msgs/MarkerArray) over DDS, checked against the
# map the service loaded (lanegeo_service's own map loader) and its poses and statuses.
lanegeo_add_gtest(NAME test_service_markers
                  SOURCES test_service_markers.cpp ${PROJECT_SOURCE_DIR}/clients/src/dds_client.cpp
                  LIBS lanegeo_service_test_support lanegeo_service LABELS integration TIMEOUT 200)
target_include_directories(test_service_markers PRIVATE ${PROJECT_SOURCE_DIR}/clients/src)
target_link_libraries(test_service_markers PRIVATE CLI11::CLI11)
add_dependencies(test_service_markers ${service_test_deps})
# Issue 12: 0 / 10 / 25 / 50 % of the input messages lost on the wire (replay --drop-percent),
# four services in turn, a 426-frame drive at 4x real time each (~1 min). Label realtime:
# under ASan the service processed 26-64 of the frames of each replay, the rest overflowed.
lanegeo_add_gtest(NAME test_service_wire_loss SOURCES test_service_wire_loss.cpp
                  LIBS lanegeo_service_test_support lanegeo_eval LABELS integration realtime TIMEOUT 300)
add_dependencies(test_service_wire_loss ${service_test_deps})
# Issue 12: `lanegeo bench soak` in short (1500 frames, ~20 s); the long run is `make soak`.
lanegeo_add_gtest(NAME test_bench_soak SOURCES test_bench_soak.cpp
                  LIBS lanegeo_service_test_support LABELS integration TIMEOUT 300)
add_dependencies(test_bench_soak ${service_test_deps})
# Issue 12: DDS Security (config/fastdds/secure.xml, config/security/make-keystore.sh),
# keystores made in a temporary directory at test time.
add_library(lanegeo_security_test_support STATIC security_support.cpp)
target_link_libraries(lanegeo_security_test_support PUBLIC lanegeo_service_test_support)
lanegeo_target_warnings(lanegeo_security_test_support)
lanegeo_add_gtest(NAME test_dds_security SOURCES test_dds_security.cpp
                  LIBS lanegeo_security_test_support LABELS integration TIMEOUT 120)
lanegeo_add_gtest(NAME test_service_security SOURCES test_service_security.cpp
                  LIBS lanegeo_security_test_support LABELS integration TIMEOUT 200)
add_dependencies(test_service_security ${service_test_deps})
