# The Qt-free annotation model.
add_library(rgbd_annotation
  annotation_track.cc
  annotation_io.cc
  annotation_location.cc
  annotation_session.cc
  journal.cc
  export.cc
  effort.cc
  timeline.cc
  review.cc
  depth_panel_data.cc
  projection_track.cc
  projection_review.cc
)
rgbd_precompile_headers(rgbd_annotation)
target_link_libraries(rgbd_annotation PUBLIC rgbd_tracking)
