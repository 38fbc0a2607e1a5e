# One test binary per source file of tracking/synth/ with an API of its own;
# the scene's internal parts, primitives and textures are tested through
# SynthScene and RenderSynth.
foreach(name
    synth_random
    synth_render
    synth_scene
    synth_sensor
    synth_sequence
    synth_spec
    synth_suite
  )
  rgbd_test(NAME tracking_synth_${name}_test SOURCES ${name}_test.cc
            LIBS rgbd_tracking_synth opencv_imgcodecs nlohmann_json::nlohmann_json)
endforeach()
