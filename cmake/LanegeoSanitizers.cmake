# Sanitizer and fuzzing builds (README.md, "Fuzzing and sanitizers"). Included before any
# target is defined, so every target -- our libraries, the generated IDL types, tests,
# executables -- is compiled with the same instrumentation.
#
#   -DLANEGEO_SANITIZE=address,undefined   (make test-asan; gcc or clang)
#   -DLANEGEO_FUZZ=ON                      (make fuzz; clang: libFuzzer's coverage
#                                          instrumentation, tests/fuzz/ targets)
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
