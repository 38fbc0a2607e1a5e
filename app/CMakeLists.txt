add_executable(rgbdtrack
  main.cc
  dataset_flags.cc
  progress_bar.cc
  synth_command.cc
  annotate_command.cc
  info_command.cc
  eval_command.cc
  track_command.cc
  tune_command.cc
  effort_command.cc
  convert_command.cc
  keys_command.cc
  project_command.cc
)
target_link_libraries(rgbdtrack PRIVATE rgbd_tracking rgbd_annotation CLI11::CLI11)
# CLI11 and JSON are most of each command's compile time.
target_precompile_headers(rgbdtrack PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp> <opencv2/core.hpp>)
if(RGBD_BUILD_GUI)
  target_link_libraries(rgbdtrack PRIVATE rgbd_ui)
  target_compile_definitions(rgbdtrack PRIVATE RGBD_WITH_GUI=1)
endif()
