# Types (box, frame, camera), errors, logging, progress, the worker pool,
# text parsing, the per-thread random generator and the depth colour map.
add_library(rgbd_tracking_core
  box.cc
  data_error.cc
  depth_colormap.cc
  logging.cc
  parallel_for.cc
  shard.cc
  stage_profile.cc
  text_io.cc
  thread_rand.cc
)
rgbd_precompile_headers(rgbd_tracking_core)
target_link_libraries(rgbd_tracking_core
  PUBLIC
    opencv_core
    opencv_imgproc
    Eigen3::Eigen
  PRIVATE
    spdlog::spdlog
    Threads::Threads
)
target_include_directories(rgbd_tracking_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
