# One test binary per source file of tracking/tune/.
foreach(name
    config_evaluation
    coordinate_search
    recovery_fit
    tune_job
  )
  rgbd_test(NAME tracking_tune_${name}_test SOURCES ${name}_test.cc
            LIBS rgbd_tracking_tune rgbd_tracking_synth opencv_imgcodecs)
endforeach()
