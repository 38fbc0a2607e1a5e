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
    thread_rand
    tum_format
    vot_format
    synth_scene
    synth_render
    synth_suite
    dataset
    evaluation
    failure_spans
    eval_job
    hog_features
    svm_detector
    flow_tracker
    depth_model
    baseline_tracker
    tracker
    opencv_trackers
    ct_tracker
    track_job
    point_cloud
  )
  rgbd_test(NAME tracking_${name}_test SOURCES ${name}_test.cc LIBS ${TRACKING_TEST_LIBS})
endforeach()
# Compares our defaults with OpenCV's Params().
target_link_libraries(tracking_opencv_trackers_test PRIVATE opencv_tracking opencv_video)
# Compares our HOG with VLFeat's vl_hog_put_image.
target_link_libraries(tracking_hog_features_test PRIVATE rgbd::vlfeat)
