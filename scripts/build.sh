#!/usr/bin/env bash
# Installs the dependencies (when missing), configures and builds rgbdtrack.
#   RGBD_BUILD_DIR   build folder (default: build)
#   RGBD_CMAKE_ARGS  extra CMake arguments, e.g. -DRGBD_SANITIZE=ON
set -euo pipefail
cd "$(dirname "$0")/.."

./scripts/install_deps.sh
build_dir=${RGBD_BUILD_DIR:-build}
extra=()
if [ "${CI:-}" = "true" ]; then extra+=(-DRGBD_WERROR=ON); fi
# shellcheck disable=SC2086  # RGBD_CMAKE_ARGS is a list of arguments
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "${extra[@]}" ${RGBD_CMAKE_ARGS:-} >/dev/null
cmake --build "$build_dir" -j "$(nproc)"
