# Libraries, in dependency order: core <- io <- sim, eval.
add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(sim)
add_subdirectory(eval)
