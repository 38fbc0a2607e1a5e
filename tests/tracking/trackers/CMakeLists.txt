# One test binary per source file of tracking/trackers/.
foreach(name
    baseline_params
    baseline_tracker
    ct_tracker
    depth_model
    flow_tracker
    hog_features
    opencv_trackers
    point_cloud
    recovery_model
    svm_detector
    track_job
    tracker
  )
  rgbd_test(NAME tracking_trackers_${name}_test SOURCES ${name}_test.cc
            LIBS rgbd_tracking_trackers rgbd_tracking_synth rgbd_tracking_eval opencv_imgcodecs nlohmann_json::nlohmann_json)
endforeach()
# Compares our defaults with OpenCV's Params().
target_link_libraries(tracking_trackers_opencv_trackers_test PRIVATE opencv_tracking opencv_video)
# Compares our HOG with VLFeat's vl_hog_put_image.
target_link_libraries(tracking_trackers_hog_features_test PRIVATE rgbd::vlfeat)
