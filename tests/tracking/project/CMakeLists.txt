# One test binary per source file of tracking/project/.
foreach(name
    object_model
    project_job
    time_offset
  )
  rgbd_test(NAME tracking_project_${name}_test SOURCES ${name}_test.cc
            LIBS rgbd_tracking_project rgbd_tracking_synth opencv_imgcodecs opencv_imgproc)
endforeach()
