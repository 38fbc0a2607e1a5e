# Synthetic RGBD scenes with exact ground truth, and the built-in suite.
add_library(rgbd_tracking_synth
  synth_render.cc
  synth_scene.cc
  synth_suite.cc
)
target_link_libraries(rgbd_tracking_synth
  PUBLIC
    rgbd_tracking_io
)
