# lanegeo_add_gtest(NAME <name> SOURCES <files...> LIBS <targets...> LABELS <labels...>
#                   [TIMEOUT <seconds>] [BUILD_ONLY])
# Builds a GoogleTest executable into build/bin/, registers it with CTest under <name>
# and tags it with CTest labels (unit, integration, slow) so `ctest -L unit` selects a kind.
# The environment of every test carries LANEGEO_DATA_DIR (unless already set by the caller)
# and LANEGEO_SOURCE_DIR. BUILD_ONLY builds the executable without registering it (the
# caller adds its own tests, e.g. one per gtest filter) and sets <name>_TEST_ENVIRONMENT
# in the caller's scope to that environment.
function(lanegeo_add_gtest)
  cmake_parse_arguments(T "BUILD_ONLY" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_NAME OR NOT T_SOURCES OR NOT T_LABELS)
    message(FATAL_ERROR "lanegeo_add_gtest: NAME, SOURCES and LABELS are required")
  endif()
  find_package(GTest REQUIRED)
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  lanegeo_target_warnings(${T_NAME})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  set(data_dir "${LANEGEO_DATA_DIR}")
  if(DEFINED ENV{LANEGEO_DATA_DIR})
    set(data_dir "$ENV{LANEGEO_DATA_DIR}")
  endif()
  set(test_env "LANEGEO_DATA_DIR=${data_dir};LANEGEO_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  if(T_BUILD_ONLY)
    set(${T_NAME}_TEST_ENVIRONMENT "${test_env}" PARENT_SCOPE)
    return()
  endif()
  add_test(NAME ${T_NAME} COMMAND ${T_NAME})
  set_tests_properties(${T_NAME} PROPERTIES
    LABELS "${T_LABELS}"
    TIMEOUT ${T_TIMEOUT}
    ENVIRONMENT "${test_env}")
endfunction()
