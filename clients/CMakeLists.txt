# The `lanegeo` command line. Offline commands (sim, run, eval) need no DDS; the DDS
# commands (selftest, replay, load-map, echo, bench dds) are compiled in when
# LANEGEO_WITH_DDS is on.
add_executable(lanegeo
  src/main.cpp
)
target_link_libraries(lanegeo PRIVATE CLI11::CLI11)
if(LANEGEO_WITH_DDS)
  target_sources(lanegeo PRIVATE src/cmd_selftest.cpp)
  target_link_libraries(lanegeo PRIVATE lanegeo_dds)
  target_compile_definitions(lanegeo PRIVATE LANEGEO_WITH_DDS)
endif()
lanegeo_target_warnings(lanegeo)
