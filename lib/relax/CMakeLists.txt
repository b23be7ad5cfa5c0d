# lanegeo_relax: the convex-relaxation baseline of the paper's comparison (Carlone &
# Calafiore 2018): the window's outlier-robust problem as a semidefinite program, solved
# with CSDP (Debian libsdp-dev). An offline baseline: lanegeo_eval links it, the service
# does not. No DDS, no I/O, no printing (CSDP runs with its printing off).
find_path(CSDP_INCLUDE_DIR csdp/declarations.h)
find_library(CSDP_LIBRARY sdp)
if(NOT CSDP_INCLUDE_DIR OR NOT CSDP_LIBRARY)
  message(FATAL_ERROR "lanegeo_relax needs CSDP: apt-get install libsdp-dev "
                      "(cmake/debian-packages.txt; `make deps` installs it)")
endif()
add_library(lanegeo_relax
  src/sdp_solver.cpp
  src/window_relaxation.cpp
  src/convex_relaxation_selector.cpp)
target_include_directories(lanegeo_relax PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(lanegeo_relax SYSTEM PRIVATE ${CSDP_INCLUDE_DIR})
# CSDP's BLAS and LAPACK calls resolve to the reference implementations, linked statically
# into every executable that links lanegeo_relax (libsdp.so's references then bind to those
# copies, which the executable exports; relax_reproducible_test checks the outcome).
# Debian's default libblas.so.3 is ATLAS, which Ceres' packages pull in: its kernels take
# alignment-dependent paths, and CSDP allocates some of its vectors itself (the line
# search's Lanczos vectors), so with ATLAS the same drive gave the convex_relaxation preset
# different trajectories in two processes, and in one process after other allocations.
find_library(REFERENCE_LAPACK_STATIC liblapack.a PATHS /usr/lib/x86_64-linux-gnu/lapack NO_DEFAULT_PATH)
find_library(REFERENCE_BLAS_STATIC libblas.a PATHS /usr/lib/x86_64-linux-gnu/blas NO_DEFAULT_PATH)
find_library(GFORTRAN_LIBRARY NAMES gfortran libgfortran.so.5)
if(NOT REFERENCE_LAPACK_STATIC OR NOT REFERENCE_BLAS_STATIC OR NOT GFORTRAN_LIBRARY)
  message(FATAL_ERROR "lanegeo_relax needs the reference BLAS and LAPACK archives: apt-get install "
                      "libblas-dev liblapack-dev libgfortran-12-dev (cmake/debian-packages.txt)")
endif()
target_link_libraries(lanegeo_relax PUBLIC lanegeo_core PRIVATE ${CSDP_LIBRARY} ${GFORTRAN_LIBRARY})
# The routines libsdp.so calls (nm -D --undefined-only libsdp.so.0) are undefined from the
# start of every link, and the two archives come right after, before the objects and every
# library: ld pulls their members there, whatever the rest of the link order (later, the
# shared ATLAS that Ceres brings would satisfy them instead).
set(csdp_blas_lapack_symbols dasum_ ddot_ dgemm_ dgemv_ dnrm2_ dpotrf_ dpotrs_ dtrtri_ idamax_)
list(TRANSFORM csdp_blas_lapack_symbols PREPEND "LINKER:--undefined=")
target_link_options(lanegeo_relax INTERFACE ${csdp_blas_lapack_symbols}
                    ${REFERENCE_LAPACK_STATIC} ${REFERENCE_BLAS_STATIC})
set_target_properties(lanegeo_relax PROPERTIES POSITION_INDEPENDENT_CODE ON)
lanegeo_target_warnings(lanegeo_relax)
