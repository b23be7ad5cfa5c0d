# lanegeo_target_warnings(<target>)
# Our own code compiles with strict warnings as errors. Generated code (IDL types) does not
# go through this function, so its warnings never break the build.
function(lanegeo_target_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror)
endfunction()
