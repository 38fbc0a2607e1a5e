# One test binary per source file of tracking/.
set(TRACKING_TEST_LIBS rgbd_tracking opencv_imgcodecs nlohmann_json::nlohmann_json)

foreach(name
    box
    data_error
    depth_codec
    depth_colormap
    frame_cache
    frame_loader
    logging
    ptb_format
    sequence
    sequence_info
    text_io
    tum_format
    vot_format
    synth_scene
    synth_render
    synth_suite
    dataset
    evaluation
    eval_job
  )
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}_test.cc)
    rgbd_test(NAME tracking_${name}_test SOURCES ${name}_test.cc LIBS ${TRACKING_TEST_LIBS})
  endif()
endforeach()
