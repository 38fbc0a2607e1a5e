# The benchmark protocol (paper section 4.3), failure spans, batch evaluation.
add_library(rgbd_tracking_eval
  evaluation.cc
  eval_job.cc
  eval_staging.cc
  failure_spans.cc
)
rgbd_precompile_headers(rgbd_tracking_eval)
target_link_libraries(rgbd_tracking_eval
  PUBLIC
    rgbd_tracking_io
  PRIVATE
    nlohmann_json::nlohmann_json
)
