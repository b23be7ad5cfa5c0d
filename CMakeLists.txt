# lanegeo: geo-referencing of vehicles by lane-marking data association (RA-L 2022 method).
# Folders are CMake targets and dependency boundaries (see README.md, "Layout").
cmake_minimum_required(VERSION 3.22)
project(lanegeo VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Every executable (service, CLI, tests, benchmarks) lands in build/bin/.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(LANEGEO_WITH_DDS "Build the DDS parts (IDL types, service, DDS clients)" ON)
option(LANEGEO_BUILD_TESTS "Build the test suite" ON)
option(LANEGEO_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(LANEGEO_CCACHE "Compile through ccache when it is installed" ON)

# ccache (in cmake/debian-packages.txt): a build of sources already compiled once, such as
# a fresh clone or the container image's builder, comes from its cache. CCACHE_BASEDIR makes
# the paths under the source tree relative, so clones in other directories share entries.
if(LANEGEO_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(LANEGEO_CCACHE_PROGRAM ccache)
  if(LANEGEO_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER
        ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} ${LANEGEO_CCACHE_PROGRAM})
  endif()
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake /usr/share/cmake/geographiclib)
include(LanegeoWarnings)
include(LanegeoSanitizers)
include(LanegeoTesting)

# Dependencies: Debian 12 packages only (cmake/debian-packages.txt), no downloads.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GeographicLib REQUIRED)  # FindGeographicLib.cmake: GeographicLib_LIBRARIES
find_package(nanoflann REQUIRED)
find_package(pugixml REQUIRED)
find_package(CLI11 REQUIRED)
if(LANEGEO_WITH_DDS)
  find_package(fastcdr REQUIRED)
  find_package(fastrtps 2.9 REQUIRED)
  include(LanegeoIdl)
endif()

# Data shared between developers (real maps); tests skip with a reason when it is absent.
set(LANEGEO_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Directory with the shared lane-marking maps (env LANEGEO_DATA_DIR overrides at run time)")

enable_testing()

if(LANEGEO_WITH_DDS)
  add_subdirectory(idl)
endif()
add_subdirectory(lib)
if(LANEGEO_WITH_DDS)
  add_subdirectory(service)
endif()
add_subdirectory(clients)
if(LANEGEO_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(LANEGEO_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
