# rgbd_test(NAME <name> SOURCES <files...> LIBS <targets...> [MAIN <target>]
#           [LABELS <labels...>])
# One GoogleTest binary per source file, registered with ctest under its own
# name. MAIN is the library holding main() (default: rgbd_test_main; the GUI
# tests use rgbd_ui_test_main, which creates the QApplication).
function(rgbd_test)
  cmake_parse_arguments(ARG "" "NAME;MAIN" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT ARG_MAIN)
    set(ARG_MAIN rgbd_test_main)
  endif()
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBS} ${ARG_MAIN})
  add_test(NAME ${ARG_NAME} COMMAND ${ARG_NAME})
  set_tests_properties(${ARG_NAME} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
    TIMEOUT 600)
  if(ARG_LABELS)
    set_tests_properties(${ARG_NAME} PROPERTIES LABELS "${ARG_LABELS}")
  endif()
endfunction()
