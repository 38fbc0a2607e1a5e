add_library(rgbd_ui_test_main STATIC ui_test_main.cc)
target_link_libraries(rgbd_ui_test_main PUBLIC rgbd_test_support rgbd_ui Qt5::Test)

set(UI_TEST_LIBS rgbd_ui rgbd_tracking Qt5::Test opencv_imgcodecs)
rgbd_test(NAME ui_frame_view_test SOURCES frame_view_test.cc LIBS ${UI_TEST_LIBS} MAIN rgbd_ui_test_main LABELS gui)
rgbd_test(NAME ui_job_runner_test SOURCES job_runner_test.cc LIBS ${UI_TEST_LIBS} MAIN rgbd_ui_test_main LABELS gui)
rgbd_test(NAME ui_log_panel_test SOURCES log_panel_test.cc LIBS ${UI_TEST_LIBS} MAIN rgbd_ui_test_main LABELS gui)
rgbd_test(NAME ui_sequence_controller_test SOURCES sequence_controller_test.cc LIBS ${UI_TEST_LIBS} MAIN rgbd_ui_test_main LABELS gui)
rgbd_test(NAME ui_main_window_test SOURCES main_window_test.cc LIBS ${UI_TEST_LIBS} MAIN rgbd_ui_test_main LABELS gui)
