# Speed benchmarks (Google Benchmark): figures are ratios to a peer run in the
# same process, never absolute times asserted in a test.
add_executable(sequence_io_bench sequence_io_bench.cc)
target_link_libraries(sequence_io_bench PRIVATE rgbd_tracking opencv_imgcodecs benchmark::benchmark)

add_executable(tracker_bench tracker_bench.cc)
target_link_libraries(tracker_bench PRIVATE rgbd_tracking rgbd::vlfeat opencv_imgproc benchmark::benchmark)
target_compile_definitions(tracker_bench PRIVATE RGBD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
