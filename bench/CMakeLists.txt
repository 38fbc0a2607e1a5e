# Speed benchmarks (Google Benchmark): figures are ratios to a peer run in the
# same process, never absolute times asserted in a test.
add_executable(sequence_io_bench sequence_io_bench.cc)
target_link_libraries(sequence_io_bench PRIVATE rgbd_tracking opencv_imgcodecs benchmark::benchmark)

add_executable(tracker_bench tracker_bench.cc)
target_link_libraries(tracker_bench PRIVATE rgbd_tracking rgbd::vlfeat opencv_imgproc benchmark::benchmark)
target_compile_definitions(tracker_bench PRIVATE RGBD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The annotator window's latencies (issue 17): a Qt program on the real
# MainWindow that prints a table of figures beside their goals.
# scripts/gui_bench.sh builds and runs it under xvfb-run.
if(TARGET rgbd_ui)
  add_executable(gui_latency_bench gui_latency_bench.cc)
  target_link_libraries(gui_latency_bench PRIVATE rgbd_ui rgbd_annotation rgbd_tracking Qt5::Test
                                                  nlohmann_json::nlohmann_json)
  if(RGBD_BUILD_TESTS)
    # A smoke run so that it cannot rot: a short demo, a few samples a row;
    # it checks the exit status and that every row is printed, never a time.
    if(RGBD_XVFB_RUN)
      set(gui_bench_command ${RGBD_XVFB_RUN} -a -s "-screen 0 1600x1200x24")
      set(gui_bench_platform xcb)
    else()
      set(gui_bench_command "")
      set(gui_bench_platform offscreen)
    endif()
    add_test(NAME gui_latency_bench_smoke
             COMMAND ${CMAKE_COMMAND} "-DBENCH=$<TARGET_FILE:gui_latency_bench>"
                     "-DRUNNER=${gui_bench_command}"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/gui_latency_smoke.cmake)
    set_tests_properties(gui_latency_bench_smoke PROPERTIES
      LABELS "bench"
      ENVIRONMENT "QT_QPA_PLATFORM=${gui_bench_platform}"
      TIMEOUT 600)
  endif()
endif()
