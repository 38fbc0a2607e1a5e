# The tests' own code is compiled without optimization: it is half of every
# build's compile time and runs for seconds; the code under test keeps the
# build type's flags (the libraries are built outside this folder). The last
# -O wins, so this overrides the build type's -O2/-O3/-O1.
add_compile_options(-O0)

# One precompiled header of what nearly every test includes, reused by the
# non-GUI tests (rgbd_test: same flags; the GUI tests' Qt flags differ).
add_library(rgbd_test_pch OBJECT pch.cc)
target_link_libraries(rgbd_test_pch PUBLIC GTest::gtest opencv_core)
target_precompile_headers(rgbd_test_pch PRIVATE
  <filesystem> <string> <vector> <gtest/gtest.h> <opencv2/core.hpp>)

add_library(rgbd_test_support STATIC test_main.cc)
target_compile_definitions(rgbd_test_support PRIVATE RGBD_TEST_MAIN_EXTERNAL=1
                           RGBD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(rgbd_test_support PUBLIC GTest::gtest opencv_core)

add_library(rgbd_test_main STATIC test_main.cc)
target_link_libraries(rgbd_test_main PUBLIC GTest::gtest opencv_core)
target_compile_definitions(rgbd_test_main PRIVATE RGBD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# ctest -j starts the tests of highest COST first; without it a fresh build
# runs them in the order above and can end on one long test alone. The
# seconds each took in the sanitizer build (.ci/run), where it matters most;
# rgbd_test (cmake/RgbdHelpers.cmake) sets them (and tests/app the shell
# script's, app_sharded_benchmark_test's: 36).
set(RGBD_TEST_COSTS
  tracking_trackers_baseline_tracker_test 155
  annotation_effort_test 95
  app_convert_command_test 76
  ui_main_window_test 48
  tracking_synth_synth_suite_test 29
  app_effort_command_test 27
  app_tune_command_test 24
  tracking_tune_config_evaluation_test 22
  app_cli_test 21
  tracking_trackers_opencv_trackers_test 19
  tracking_tune_tune_job_test 18
  app_track_command_test 17)

add_subdirectory(tracking)
add_subdirectory(annotation)
add_subdirectory(app)
add_subdirectory(fuzz)
add_subdirectory(install)
if(RGBD_BUILD_GUI)
  add_subdirectory(ui)
endif()

# The include lines follow the layering of DESIGN.md section 1.
add_test(NAME layering_test
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layering_check.cmake)

