# One test binary per source file of tracking/eval/.
foreach(name
    eval_job
    eval_staging
    evaluation
    failure_spans
  )
  rgbd_test(NAME tracking_eval_${name}_test SOURCES ${name}_test.cc
            LIBS rgbd_tracking_eval opencv_imgcodecs nlohmann_json::nlohmann_json)
endforeach()
