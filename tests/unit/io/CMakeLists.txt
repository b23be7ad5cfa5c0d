# One test file per component of lanegeo_io.
lanegeo_add_gtest(NAME io_unit_tests
  SOURCES
    test_projection.cpp
    test_osm_real_maps.cpp
    test_osm_map_loader.cpp
    test_geojson_map_loader.cpp
    test_map_writer.cpp
    test_dataset_info.cpp
    test_tum.cpp
    test_detection_reader.cpp
    test_detection_writer.cpp
    test_dataset.cpp
  LIBS lanegeo_io
  LABELS unit)
target_include_directories(io_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# Localizer parameters from YAML (the loader lives in lanegeo_io, the parameters in core).
lanegeo_add_gtest(NAME test_localizer_config_yaml SOURCES test_localizer_config_yaml.cpp
                  LIBS lanegeo_io yaml-cpp LABELS unit)
