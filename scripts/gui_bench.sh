#!/usr/bin/env bash
# Builds and runs the annotator window's latency benchmark (bench/gui_latency_bench.cc)
# under a virtual display, and prints its table of figures and goals.
#   RGBD_BUILD_DIR  build folder (default: build)
#   arguments       passed to the bench, e.g. --quick or --frames 1000
# The build uses at most RGBD_JOBS jobs (default 2).
set -euo pipefail
cd "$(dirname "$0")/.."

build_dir=${RGBD_BUILD_DIR:-build}
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  ./scripts/install_deps.sh
  cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
cmake --build "$build_dir" -j "${RGBD_JOBS:-2}" --target gui_latency_bench
if ! command -v xvfb-run >/dev/null; then
  echo "gui_bench: xvfb-run not found (Debian package xvfb; scripts/install_deps.sh installs it)" >&2
  exit 2
fi
# A screen larger than the window (1280x860), 24-bit, as the GUI tests use.
QT_QPA_PLATFORM=xcb exec xvfb-run -a -s "-screen 0 1600x1200x24" \
  "$build_dir/bin/gui_latency_bench" "$@"
