# Qt 5 Widgets (+ Charts, + VTK adapters): windows, views, workers.
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)

add_library(rgbd_ui
  annotation_controller.cc
  benchmark_runner.cc
  depth_histogram_panel.cc
  failure_inspector.cc
  form_dialog.cc
  failure_plot.cc
  frame_view.cc
  html_report.cc
  image_convert.cc
  job_runner.cc
  key_map.cc
  key_map_dialog.cc
  log_panel.cc
  main_window.cc
  point_cloud_view.cc
  projection_runner.cc
  report_charts.cc
  results_model.cc
  review_panel.cc
  sequence_controller.cc
  resources.cc
  shortcuts_dialog.cc
  timeline_controller.cc
  timeline_strip.cc
  ${RGBD_RESOURCES}
)
target_link_libraries(rgbd_ui
  PUBLIC
    rgbd_annotation
    rgbd_tracking
    Qt5::Widgets
    Qt5::Charts
    Qt5::Svg
  PRIVATE
    opencv_imgproc
    ${VTK_LIBRARIES}
)
vtk_module_autoinit(TARGETS rgbd_ui MODULES ${VTK_LIBRARIES})
# Qt's headers are most of each file's compile time.
target_precompile_headers(rgbd_ui PRIVATE <QtWidgets/QtWidgets> <opencv2/core.hpp>)
