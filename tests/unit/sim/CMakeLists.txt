# lanegeo_sim: one test file per component.
foreach(component network gauss_markov route trajectory odometry detections scenarios envelope golden_drives)
  lanegeo_add_gtest(NAME test_sim_${component} SOURCES ${component}_test.cpp
                    LIBS lanegeo_sim LABELS unit)
endforeach()
# Drives over the shared Lanelet2 maps (skipped with a reason when ../shared/data is absent).
lanegeo_add_gtest(NAME test_sim_map_drives SOURCES map_drive_test.cpp
                  LIBS lanegeo_sim lanegeo_io LABELS unit)
