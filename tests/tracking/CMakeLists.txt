# Mirrors tracking/: one folder per library.
add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(trackers)
add_subdirectory(eval)
add_subdirectory(synth)
add_subdirectory(tune)
add_subdirectory(project)
