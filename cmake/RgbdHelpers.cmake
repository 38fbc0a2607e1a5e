# rgbd_test(NAME <name> SOURCES <files...> LIBS <targets...> [MAIN <target>]
#           [LABELS <labels...>] [XVFB])
# One GoogleTest binary per source file, registered with ctest under its own
# name. MAIN is the library holding main() (default: rgbd_test_main; the GUI
# tests use rgbd_ui_test_main, which creates the QApplication). XVFB: the
# test needs real OpenGL (the VTK 3D view), which Qt's offscreen platform
# cannot give, so it runs on the xcb platform under xvfb-run (Debian package
# xvfb, Mesa); without xvfb-run it runs offscreen and its GL tests skip.
find_program(RGBD_XVFB_RUN xvfb-run)
function(rgbd_test)
  cmake_parse_arguments(ARG "XVFB" "NAME;MAIN" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT ARG_MAIN)
    set(ARG_MAIN rgbd_test_main)
  endif()
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBS} ${ARG_MAIN})
  # The non-GUI tests share one precompiled header (tests/CMakeLists.txt). A
  # shared one of Qt's headers changed what QTest's mouse functions do in the
  # GUI tests (a drag lost a frame), so those parse their headers.
  if(ARG_MAIN STREQUAL "rgbd_test_main" AND TARGET rgbd_test_pch)
    target_precompile_headers(${ARG_NAME} REUSE_FROM rgbd_test_pch)
  endif()
  if(ARG_XVFB AND RGBD_XVFB_RUN)
    add_test(NAME ${ARG_NAME}
             COMMAND ${RGBD_XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:${ARG_NAME}>)
    set(platform xcb)
  else()
    add_test(NAME ${ARG_NAME} COMMAND ${ARG_NAME})
    set(platform offscreen)
  endif()
  set_tests_properties(${ARG_NAME} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=${platform}"
    TIMEOUT 600)
  if(ARG_XVFB AND NOT RGBD_XVFB_RUN)
    message(STATUS "xvfb-run not found: ${ARG_NAME} will skip its OpenGL tests (install xvfb)")
    set_tests_properties(${ARG_NAME} PROPERTIES SKIP_REGULAR_EXPRESSION "needs OpenGL")
  endif()
  if(ARG_LABELS)
    set_tests_properties(${ARG_NAME} PROPERTIES LABELS "${ARG_LABELS}")
  endif()
  # Leak detection stays on for the core; Qt's platform plugins and
  # fontconfig keep process-lifetime allocations that are not ours, so the
  # GUI tests run without it (memory errors are still caught).
  list(FIND RGBD_TEST_COSTS ${ARG_NAME} cost_at)
  if(cost_at GREATER_EQUAL 0)
    math(EXPR cost_at "${cost_at} + 1")
    list(GET RGBD_TEST_COSTS ${cost_at} cost)
    set_tests_properties(${ARG_NAME} PROPERTIES COST ${cost})
  endif()
  if(RGBD_SANITIZE AND "gui" IN_LIST ARG_LABELS)
    set_property(TEST ${ARG_NAME} APPEND PROPERTY ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
  endif()
endfunction()

# rgbd_precompile_headers(<target>)
# The standard and OpenCV headers nearly every source of the Qt-free
# libraries includes, parsed once a library instead of once a file.
function(rgbd_precompile_headers target)
  target_precompile_headers(${target} PRIVATE
    <algorithm> <cmath> <cstdint> <filesystem> <functional> <memory> <optional>
    <stdexcept> <string> <utility> <vector> <opencv2/core.hpp>)
endfunction()
