# Fuzz targets of the readers of users' files (README.md here). Every build
# has a replayer per target that ctest runs over its seeds and regressions;
# with RGBD_FUZZ (clang, with RGBD_SANITIZE) each target is also a libFuzzer
# program, which scripts/fuzz.sh runs for a fixed time.
add_library(rgbd_fuzz_support STATIC fuzz_support.cc)
target_link_libraries(rgbd_fuzz_support PUBLIC rgbd_tracking_core PRIVATE opencv_imgcodecs)

set(rgbd_fuzz_targets
  ptb_sequence:rgbd_tracking_io
  ptb_text:rgbd_tracking_io
  tum:rgbd_tracking_io
  poses:rgbd_tracking_io
  vot:rgbd_tracking_io
  dataset:rgbd_tracking_io
  annotation:rgbd_annotation
  eval_report:rgbd_tracking_eval
  image:rgbd_tracking_io
)
foreach(entry ${rgbd_fuzz_targets})
  string(REPLACE ":" ";" pair ${entry})
  list(GET pair 0 name)
  list(GET pair 1 library)
  add_library(rgbd_fuzz_${name} OBJECT fuzz_${name}.cc)
  target_link_libraries(rgbd_fuzz_${name} PUBLIC rgbd_fuzz_support ${library})

  add_executable(fuzz_${name}_replay fuzz_replay_main.cc)
  target_link_libraries(fuzz_${name}_replay PRIVATE rgbd_fuzz_${name})
  add_test(NAME fuzz_${name}_replay
           COMMAND fuzz_${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name}
                   ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  set_tests_properties(fuzz_${name}_replay PROPERTIES LABELS fuzz TIMEOUT 120)

  if(RGBD_FUZZ)
    add_executable(fuzz_${name})
    target_link_libraries(fuzz_${name} PRIVATE rgbd_fuzz_${name})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
