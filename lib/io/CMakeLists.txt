# lanegeo_io: map loaders/writers (OSM XML in Lanelet2/JOSM conventions, GeoJSON) with the
# UTM/local projection, and the dataset reader/writer (../shared/docs/dataset-format.md).
add_library(lanegeo_io
  src/io_error.cpp
  src/parse_number.cpp
  src/projection.cpp
  src/marking_tags.cpp
  src/lane_builder.cpp
  src/osm_element_scanner.cpp
  src/osm_reader.cpp
  src/geojson_reader.cpp
  src/map_loader.cpp
  src/map_validation.cpp
  src/osm_writer.cpp
  src/geojson_writer.cpp
  src/map_writer.cpp
  src/dataset_info.cpp
  src/tum.cpp
  src/detection_reader.cpp
  src/detection_writer.cpp
  src/dataset.cpp
  src/localizer_config_yaml.cpp)
target_include_directories(lanegeo_io
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(lanegeo_io
  PUBLIC lanegeo_core
  PRIVATE pugixml nlohmann_json::nlohmann_json yaml-cpp ${GeographicLib_LIBRARIES})
lanegeo_target_warnings(lanegeo_io)
