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
