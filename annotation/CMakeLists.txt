# The Qt-free annotation model.
add_library(rgbd_annotation
  annotation_track.cc
)
target_link_libraries(rgbd_annotation PUBLIC rgbd_tracking)
