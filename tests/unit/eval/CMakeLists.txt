lanegeo_add_gtest(NAME eval_unit_tests
  SOURCES
    test_pose_interpolation.cpp
    test_trajectory_errors.cpp
    test_results_table.cpp
    test_svg.cpp
    test_offline_runner.cpp
  LIBS lanegeo_eval pugixml nlohmann_json::nlohmann_json
  LABELS unit)
