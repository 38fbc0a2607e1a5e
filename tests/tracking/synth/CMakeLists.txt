# One test binary per source file of tracking/synth/.
foreach(name
    synth_render
    synth_scene
    synth_suite
  )
  rgbd_test(NAME tracking_synth_${name}_test SOURCES ${name}_test.cc
            LIBS rgbd_tracking_synth opencv_imgcodecs nlohmann_json::nlohmann_json)
endforeach()
