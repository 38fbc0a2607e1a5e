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
if(RGBD_BUILD_GUI)
  add_subdirectory(ui)
endif()

# The include lines follow the layering of DESIGN.md section 1.
add_test(NAME layering_test
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layering_check.cmake)
