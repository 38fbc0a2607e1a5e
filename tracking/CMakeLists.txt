# The Qt-free core: types, sequence I/O, synthetic scenes, evaluation and
# trackers.
add_library(rgbd_tracking
  box.cc
  data_error.cc
  depth_codec.cc
  depth_colormap.cc
  frame_cache.cc
  frame_loader.cc
  logging.cc
  ptb_format.cc
  sequence.cc
  sequence_info.cc
  text_io.cc
  thread_rand.cc
  tum_format.cc
  vot_format.cc
  # Synthetic RGBD scenes with exact ground truth.
  synth_scene.cc
  synth_render.cc
  synth_suite.cc
  # Evaluation.
  dataset.cc
  evaluation.cc
  failure_spans.cc
  eval_job.cc
  # Trackers.
  tracker.cc
  opencv_trackers.cc
  ct_tracker.cc
  track_job.cc
  hog_features.cc
  svm_detector.cc
  flow_tracker.cc
  depth_model.cc
  baseline_tracker.cc
  # The annotator's 3D view, without VTK.
  point_cloud.cc
)
target_link_libraries(rgbd_tracking
  PUBLIC
    opencv_core
    opencv_imgproc
    Eigen3::Eigen
  PRIVATE
    opencv_imgcodecs
    opencv_tracking
    opencv_video
    nlohmann_json::nlohmann_json
    spdlog::spdlog
    Threads::Threads
    rgbd::vlfeat
    rgbd::liblinear
)
target_include_directories(rgbd_tracking SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
