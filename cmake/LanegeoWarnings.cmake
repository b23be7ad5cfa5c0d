# lanegeo_target_warnings(<target>)
# Our own code compiles with strict warnings as errors. Generated code (IDL types) does not
# go through this function, so its warnings never break the build.
# Under sanitizers GCC reports false -Wmaybe-uninitialized positives in libstdc++'s own
# headers (<regex>, std::function; the GCC manual warns that sanitizers cause them), so that
# one warning is off in sanitizer builds (LANEGEO_SANITIZE, cmake/LanegeoSanitizers.cmake).
function(lanegeo_target_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror)
  if(LANEGEO_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
endfunction()
