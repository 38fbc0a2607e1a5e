# Compiled into the ui library through Qt's resource compiler; nothing is
# loaded from a relative path at run time.
set(RGBD_RESOURCES ${CMAKE_CURRENT_SOURCE_DIR}/rgbdtrack.qrc PARENT_SCOPE)
