# lanegeo_core: the method. Eigen and Ceres only: no DDS, no file I/O, no printing.
add_library(lanegeo_core INTERFACE)
target_include_directories(lanegeo_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lanegeo_core INTERFACE Eigen3::Eigen)
