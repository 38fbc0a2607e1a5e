# Every external dependency of rgbdtrack is found here, and only here.
# The Debian 12 packages that provide them are installed by scripts/install_deps.sh.

find_package(Threads REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs video tracking optflow)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.2 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
# Frames are decoded with libpng and libjpeg directly (tracking/io/png_decoder.h,
# jpeg_decoder.h).
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)

# liblinear and VLFeat ship no CMake package: wrap them as imported targets.
find_path(LIBLINEAR_INCLUDE_DIR linear.h PATH_SUFFIXES liblinear)
find_library(LIBLINEAR_LIBRARY NAMES linear)
if(NOT LIBLINEAR_INCLUDE_DIR OR NOT LIBLINEAR_LIBRARY)
  message(FATAL_ERROR "liblinear not found: run scripts/install_deps.sh (Debian package liblinear-dev)")
endif()
add_library(rgbd::liblinear UNKNOWN IMPORTED)
set_target_properties(rgbd::liblinear PROPERTIES
  IMPORTED_LOCATION "${LIBLINEAR_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${LIBLINEAR_INCLUDE_DIR}")

find_path(VLFEAT_INCLUDE_DIR vl/hog.h)
find_library(VLFEAT_LIBRARY NAMES vl)
if(NOT VLFEAT_INCLUDE_DIR OR NOT VLFEAT_LIBRARY)
  message(FATAL_ERROR "VLFeat not found: run scripts/install_deps.sh (Debian package libvlfeat-dev)")
endif()
add_library(rgbd::vlfeat UNKNOWN IMPORTED)
set_target_properties(rgbd::vlfeat PROPERTIES
  IMPORTED_LOCATION "${VLFEAT_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${VLFEAT_INCLUDE_DIR}")

if(RGBD_BUILD_GUI)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets Charts Svg Concurrent Test)
  # Debian's VTK 9.1 package references MPI::MPI_C from VTK::mpi; it must exist first.
  find_package(MPI COMPONENTS C)
  find_package(VTK 9 REQUIRED COMPONENTS
    CommonCore CommonDataModel FiltersSources GUISupportQt InteractionStyle
    RenderingCore RenderingOpenGL2)
endif()

if(RGBD_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
find_package(benchmark QUIET)
