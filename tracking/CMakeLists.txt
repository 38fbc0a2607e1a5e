# The Qt-free core, one library per concern. The link lines keep the
# direction core <- io <- {trackers, eval, synth} <- tune; trackers, eval and
# synth do not use each other, and tune (which scores trackers as eval does)
# is the one place that uses both; project (ground truth from camera poses)
# sits above trackers, whose depth model it segments with
# (tests/layering_check.cmake checks the includes).
add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(trackers)
add_subdirectory(eval)
add_subdirectory(synth)
add_subdirectory(tune)
add_subdirectory(project)

# What the layers above tracking/ (annotation, ui, app) link.
add_library(rgbd_tracking INTERFACE)
target_link_libraries(rgbd_tracking
  INTERFACE
    rgbd_tracking_core
    rgbd_tracking_io
    rgbd_tracking_trackers
    rgbd_tracking_eval
    rgbd_tracking_synth
    rgbd_tracking_tune
    rgbd_tracking_project
)
