# lanegeo_add_gtest(NAME <name> SOURCES <files...> LIBS <targets...> LABELS <labels...>
#                   [TIMEOUT <seconds>] [BUILD_ONLY] [REALTIME <gtest names...>])
# Builds a GoogleTest executable into build/bin/, registers it with CTest under <name>
# and tags it with CTest labels (unit, integration, slow) so `ctest -L unit` selects a kind.
# The environment of every test carries LANEGEO_DATA_DIR (unless already set by the caller)
# and LANEGEO_SOURCE_DIR. BUILD_ONLY builds the executable without registering it (the
# caller adds its own tests, e.g. one per gtest filter) and sets <name>_TEST_ENVIRONMENT
# in the caller's scope to that environment.
# REALTIME: the executable's tests (Suite.Name) whose pass depends on real-time throughput
# (a replay at rate 1 that wants every frame's pose in time). They run as a second CTest
# entry <name>_realtime with the extra label `realtime`, which the sanitizer suites leave
# out (make test-asan, make test-tsan: the instrumented service is several times slower);
# make test runs both entries.
# LANEGEO_TEST_TIMEOUT_SCALE multiplies every test's TIMEOUT (a hang guard, not a target):
# 1, or 4 in a sanitizer build (LANEGEO_SANITIZE), where the instrumented code runs 2-10x
# slower (make test-asan, make test-tsan; README.md, "Fuzzing and sanitizers").
if(LANEGEO_SANITIZE)
  set(LANEGEO_TEST_TIMEOUT_SCALE 4 CACHE STRING "Factor on every test's TIMEOUT")
else()
  set(LANEGEO_TEST_TIMEOUT_SCALE 1 CACHE STRING "Factor on every test's TIMEOUT")
endif()
function(lanegeo_scaled_timeout out seconds)
  math(EXPR scaled "${seconds} * ${LANEGEO_TEST_TIMEOUT_SCALE}")
  set(${out} ${scaled} PARENT_SCOPE)
endfunction()

function(lanegeo_add_gtest)
  cmake_parse_arguments(T "BUILD_ONLY" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS;REALTIME" ${ARGN})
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
  lanegeo_scaled_timeout(T_TIMEOUT ${T_TIMEOUT})
  set(data_dir "${LANEGEO_DATA_DIR}")
  if(DEFINED ENV{LANEGEO_DATA_DIR})
    set(data_dir "$ENV{LANEGEO_DATA_DIR}")
  endif()
  set(test_env "LANEGEO_DATA_DIR=${data_dir};LANEGEO_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  if(NOT LANEGEO_TEST_TIMEOUT_SCALE EQUAL 1)  # the hang guards of service_test_support too
    list(APPEND test_env "LANEGEO_TEST_TIME_SCALE=${LANEGEO_TEST_TIMEOUT_SCALE}")
  endif()
  if(T_BUILD_ONLY)
    set(${T_NAME}_TEST_ENVIRONMENT "${test_env}" PARENT_SCOPE)
    return()
  endif()
  if(T_REALTIME)
    string(REPLACE ";" ":" realtime_filter "${T_REALTIME}")
    add_test(NAME ${T_NAME} COMMAND ${T_NAME} --gtest_filter=-${realtime_filter})
    add_test(NAME ${T_NAME}_realtime COMMAND ${T_NAME} --gtest_filter=${realtime_filter})
    set_tests_properties(${T_NAME}_realtime PROPERTIES
      LABELS "${T_LABELS};realtime"
      TIMEOUT ${T_TIMEOUT}
      ENVIRONMENT "${test_env}")
  else()
    add_test(NAME ${T_NAME} COMMAND ${T_NAME})
  endif()
  set_tests_properties(${T_NAME} PROPERTIES
    LABELS "${T_LABELS}"
    TIMEOUT ${T_TIMEOUT}
    ENVIRONMENT "${test_env}")
endfunction()
