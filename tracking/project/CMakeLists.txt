# Ground truth from a camera trajectory (issue 18): the time offset between
# frames and poses, the object model from a few drawn boxes (segmented with
# the trackers' depth model), its projection into every frame.
add_library(rgbd_tracking_project
  object_model.cc
  project_job.cc
  time_offset.cc
)
rgbd_precompile_headers(rgbd_tracking_project)
target_link_libraries(rgbd_tracking_project
  PUBLIC
    rgbd_tracking_io
  PRIVATE
    rgbd_tracking_trackers
    opencv_imgproc
)
