# Choosing the baseline's values on a tune split: K configurations scored in
# one pass over the frames, and the coordinate search around them.
add_library(rgbd_tracking_tune
  config_evaluation.cc
  coordinate_search.cc
  recovery_fit.cc
  tune_job.cc
)
rgbd_precompile_headers(rgbd_tracking_tune)
target_link_libraries(rgbd_tracking_tune
  PUBLIC
    rgbd_tracking_trackers
    rgbd_tracking_eval
)
