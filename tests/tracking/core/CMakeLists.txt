# One test binary per source file of tracking/core/.
foreach(name
    box
    data_error
    depth_colormap
    logging
    parallel_for
    stage_profile
    text_io
    thread_rand
  )
  rgbd_test(NAME tracking_core_${name}_test SOURCES ${name}_test.cc
            LIBS rgbd_tracking_core opencv_imgcodecs nlohmann_json::nlohmann_json)
endforeach()
