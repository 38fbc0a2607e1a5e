# The trackers behind one interface: the paper's baseline (HOG, SVM, flow,
# depth model), OpenCV's trackers, CT; batch tracking; the 3D view's points.
add_library(rgbd_tracking_trackers
  baseline_params.cc
  baseline_tracker.cc
  ct_tracker.cc
  depth_model.cc
  flow_tracker.cc
  hog_features.cc
  opencv_trackers.cc
  point_cloud.cc
  recovery_model.cc
  svm_detector.cc
  track_job.cc
  tracker.cc
)
rgbd_precompile_headers(rgbd_tracking_trackers)
target_link_libraries(rgbd_tracking_trackers
  PUBLIC
    rgbd_tracking_io
  PRIVATE
    opencv_tracking
    opencv_video
    rgbd::liblinear
    nlohmann_json::nlohmann_json
)
