# Runs the real rgbdtrack binary, as users' scripts do.
rgbd_test(NAME app_cli_test SOURCES cli_test.cc LIBS rgbd_tracking)
target_compile_definitions(app_cli_test PRIVATE
  RGBDTRACK_BINARY="$<TARGET_FILE:rgbdtrack>"
  RGBD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(app_cli_test rgbdtrack)
if(RGBD_BUILD_GUI)
  target_compile_definitions(app_cli_test PRIVATE RGBD_WITH_GUI=1)
endif()

rgbd_test(NAME app_eval_command_test SOURCES eval_command_test.cc
          LIBS rgbd_tracking nlohmann_json::nlohmann_json)
target_compile_definitions(app_eval_command_test PRIVATE
  RGBDTRACK_BINARY="$<TARGET_FILE:rgbdtrack>"
  RGBD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(app_eval_command_test rgbdtrack)

rgbd_test(NAME app_track_command_test SOURCES track_command_test.cc LIBS rgbd_tracking)
target_compile_definitions(app_track_command_test PRIVATE
  RGBDTRACK_BINARY="$<TARGET_FILE:rgbdtrack>"
  RGBD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(app_track_command_test rgbdtrack)
rgbd_test(NAME app_progress_bar_test SOURCES progress_bar_test.cc ${PROJECT_SOURCE_DIR}/app/progress_bar.cc LIBS rgbd_tracking)

if(RGBD_BUILD_GUI)
  # The key table of docs/guide.md against the window's key map.
  rgbd_test(NAME app_keys_command_test SOURCES keys_command_test.cc LIBS rgbd_tracking LABELS gui)
  target_compile_definitions(app_keys_command_test PRIVATE
    RGBDTRACK_BINARY="$<TARGET_FILE:rgbdtrack>"
    RGBD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(app_keys_command_test rgbdtrack)
endif()

rgbd_test(NAME app_tune_command_test SOURCES tune_command_test.cc LIBS rgbd_tracking)
target_compile_definitions(app_tune_command_test PRIVATE
  RGBDTRACK_BINARY="$<TARGET_FILE:rgbdtrack>"
  RGBD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(app_tune_command_test rgbdtrack)

rgbd_test(NAME app_convert_command_test SOURCES convert_command_test.cc
          LIBS rgbd_annotation rgbd_tracking)
target_compile_definitions(app_convert_command_test PRIVATE
  RGBDTRACK_BINARY="$<TARGET_FILE:rgbdtrack>"
  RGBD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(app_convert_command_test rgbdtrack)
rgbd_test(NAME app_project_command_test SOURCES project_command_test.cc LIBS rgbd_tracking)
target_compile_definitions(app_project_command_test PRIVATE
  RGBDTRACK_BINARY="$<TARGET_FILE:rgbdtrack>"
  RGBD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(app_project_command_test rgbdtrack)

rgbd_test(NAME app_effort_command_test SOURCES effort_command_test.cc
          LIBS rgbd_tracking rgbd_tracking_synth)
target_compile_definitions(app_effort_command_test PRIVATE
  RGBDTRACK_BINARY="$<TARGET_FILE:rgbdtrack>"
  RGBD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(app_effort_command_test rgbdtrack)

# scripts/sharded_benchmark.sh (the cluster example of the README) against
# one unsharded run.
add_test(NAME app_sharded_benchmark_test
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sharded_benchmark_test.sh
                 $<TARGET_FILE:rgbdtrack> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(app_sharded_benchmark_test PROPERTIES COST 36)
