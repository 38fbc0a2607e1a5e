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
endfunction()
