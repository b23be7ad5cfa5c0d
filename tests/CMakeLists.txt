add_subdirectory(unit)
add_subdirectory(integration)
# Interop of lanegeo-service with Eclipse Cyclone DDS (needs the service tests' support).
if(TARGET lanegeo_service_test_support AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/interop/CMakeLists.txt)
  add_subdirectory(interop)
endif()
if(LANEGEO_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
# A fleet across network-namespace "hosts" (a discovery server, two shards, a load generator
# joined by veths on a private bridge inside one outer `unshare -n`): kill -9 of a shard and
# its rejoin (~35 s). Skipped (77) where no network namespace can be made. Label realtime
# (left out under sanitizers): its vehicles replay at 10 Hz and the restarted shard's warm
# starts need the dead shard's recent snapshots; under ASan one vehicle started cold.
if(TARGET lanegeo-service AND TARGET lanegeo)
  add_test(NAME fleet_hosts_netns
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/netns/fleet-hosts.sh ${CMAKE_BINARY_DIR})
  lanegeo_scaled_timeout(netns_timeout 360)
  set_tests_properties(fleet_hosts_netns PROPERTIES LABELS "integration;netns;realtime" TIMEOUT ${netns_timeout}
                       SKIP_RETURN_CODE 77)
endif()
