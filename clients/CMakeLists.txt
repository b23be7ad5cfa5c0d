# The `lanegeo` command line. Offline commands (sim, run, eval) need no DDS; the DDS
# commands (selftest, replay, load-map, echo, bench dds) are compiled in when
# LANEGEO_WITH_DDS is on.
add_executable(lanegeo
  src/main.cpp
  src/cmd_sim.cpp
  src/cmd_run.cpp
  src/cmd_eval.cpp
  src/cmd_paper_tables.cpp
  src/dataset_input.cpp
  src/sim_inputs.cpp
  src/progress_bar.cpp
)
target_link_libraries(lanegeo PRIVATE CLI11::CLI11 lanegeo_eval lanegeo_sim lanegeo_io)
if(LANEGEO_WITH_DDS)
  target_sources(lanegeo PRIVATE src/cmd_selftest.cpp
    src/cmd_replay.cpp src/cmd_load_map.cpp src/cmd_echo.cpp src/cmd_status.cpp
    src/cmd_bench_dds.cpp src/cmd_bench_soak.cpp src/soak_report.cpp src/dds_client.cpp src/dds_service_link.cpp src/dds_replayer.cpp
    src/dds_replay_input.cpp src/dds_load_map_client.cpp src/dds_print.cpp
    src/dds_service_process.cpp
    src/cmd_fleet_sim.cpp src/cmd_bench_fleet.cpp src/bench_fleet_services.cpp src/bench_fleet_failover.cpp
    src/fleet_vehicles.cpp src/fleet_status_reader.cpp
    src/process_usage.cpp)
  target_link_libraries(lanegeo PRIVATE lanegeo_dds)
  target_compile_definitions(lanegeo PRIVATE LANEGEO_WITH_DDS)
endif()
lanegeo_target_warnings(lanegeo)
