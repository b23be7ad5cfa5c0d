# Sanitizer and fuzzing builds (README.md, "Fuzzing and sanitizers"). Included before any
# target is defined, so every target -- our libraries, the generated IDL types, tests,
# executables -- is compiled with the same instrumentation.
#
#   -DLANEGEO_SANITIZE=address,undefined   (make test-asan; gcc or clang)
#   -DLANEGEO_FUZZ=ON                      (make fuzz; clang: libFuzzer's coverage
#                                          instrumentation, tests/fuzz/ targets)
#   -DLANEGEO_SANITIZE=thread              (make test-tsan; clang-14: every executable
#                                          also links tests/sanitizers/tsan_clocklock.c)
# -fno-sanitize-recover=all turns every UBSan report into an abort, so a test (or a fuzz
# run) with undefined behaviour fails instead of printing and going on.
set(LANEGEO_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined")
option(LANEGEO_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)

if(LANEGEO_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LANEGEO_FUZZ needs clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++-14; "
                        "this build uses ${CMAKE_CXX_COMPILER_ID}")
  endif()
  if(NOT LANEGEO_SANITIZE)
    set(LANEGEO_SANITIZE "address,undefined" CACHE STRING "" FORCE)
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# -fdebug-prefix-map: ccache hashes the working directory of a compile with debug info
# (hash_dir), so without it a checkout at another path (a fresh clone, another worktree)
# compiles every sanitizer object again; mapped to ".", the hash is the same at any path.
if(LANEGEO_SANITIZE)
  add_compile_options(-fsanitize=${LANEGEO_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g1 -fdebug-prefix-map=${PROJECT_SOURCE_DIR}=.)
  add_link_options(-fsanitize=${LANEGEO_SANITIZE} -fno-sanitize-recover=all)
  message(STATUS "lanegeo: sanitizers ${LANEGEO_SANITIZE}")
endif()

# ThreadSanitizer: clang-14's runtime does not intercept pthread_mutex_clocklock, with which
# Fast DDS locks its timed mutexes; tests/sanitizers/tsan_clocklock.c defines it through
# pthread_mutex_timedlock, which TSan sees. Compiled here (uninstrumented: it only forwards)
# and linked into every executable, where libfastrtps's calls resolve to it.
if(LANEGEO_SANITIZE MATCHES "thread")
  set(_clocklock_src "${PROJECT_SOURCE_DIR}/tests/sanitizers/tsan_clocklock.c")
  set(_clocklock_obj "${PROJECT_BINARY_DIR}/tsan_clocklock.o")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_clocklock_src}")
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -x c -std=c11 -O1 -fPIC -Wall -Wextra -Werror
                          -c "${_clocklock_src}" -o "${_clocklock_obj}"
                  RESULT_VARIABLE _clocklock_rc ERROR_VARIABLE _clocklock_err)
  if(NOT _clocklock_rc EQUAL 0)
    message(FATAL_ERROR "lanegeo: compiling ${_clocklock_src} failed: ${_clocklock_err}")
  endif()
  string(APPEND CMAKE_EXE_LINKER_FLAGS " ${_clocklock_obj}")
endif()
