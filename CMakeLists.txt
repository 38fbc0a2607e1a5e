cmake_minimum_required(VERSION 3.16)
# C is enabled because Debian's VTK 9.1 package needs MPI::MPI_C (see cmake/Dependencies.cmake).
project(rgbdtrack VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RGBD_WERROR "Treat compiler warnings as errors" OFF)
option(RGBD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RGBD_BUILD_TESTS "Build the tests" ON)
option(RGBD_BUILD_GUI "Build the Qt user interface" ON)
option(RGBD_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; with RGBD_SANITIZE)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(Dependencies)
include(RgbdHelpers)

add_compile_options(-Wall -Wextra -Wpedantic -Wnon-virtual-dtor)
# LLVM's linker (Debian package lld, scripts/install_deps.sh) when present:
# linking the ~100 test programs is a sixth of a build with GNU ld, a third
# of that with lld. The programs are the same either way.
include(CheckLinkerFlag)
check_linker_flag(CXX -fuse-ld=lld RGBD_HAVE_LLD)
if(RGBD_HAVE_LLD)
  add_link_options(-fuse-ld=lld)
endif()
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wshadow=local>)
else()
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wshadow-uncaptured-local>)
endif()
if(RGBD_WERROR)
  add_compile_options(-Werror)
endif()
if(RGBD_SANITIZE)
  # GCC warns that std::regex and std::function "may be used uninitialized"
  # under the sanitizers' instrumentation (false positives, not our code).
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  add_link_options(-fsanitize=address,undefined)
  # -O1 -g1 keeps line numbers in the reports and builds ~40 % faster than
  # RelWithDebInfo's -O2 -g (the sanitizer build is most of .ci/run's time).
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -g1 -DNDEBUG")
  set(CMAKE_C_FLAGS_RELWITHDEBINFO "-O1 -g1 -DNDEBUG")
endif()

if(RGBD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT RGBD_SANITIZE)
    message(FATAL_ERROR "RGBD_FUZZ needs clang (CXX=clang++) and RGBD_SANITIZE=ON")
  endif()
  # Coverage for libFuzzer in the code it explores.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Headers are included by project path ("tracking/core/box.h").
include_directories(${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(tracking)
add_subdirectory(annotation)
if(RGBD_FUZZ)
  # A fuzz build is the Qt-free core and tests/fuzz only. The other tests run
  # in the gcc builds: the tracker tests' thresholds were measured with gcc's
  # code, and 5 of them fall on the other side under clang.
  enable_testing()
  add_subdirectory(tests/fuzz)
  return()
endif()
if(RGBD_BUILD_GUI)
  add_subdirectory(resources)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
add_subdirectory(packaging)

if(RGBD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# Speed is measured in the optimized build; a sanitizer build skips them.
if(benchmark_FOUND AND NOT RGBD_SANITIZE)
  add_subdirectory(bench)
endif()
