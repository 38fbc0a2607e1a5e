#!/usr/bin/env bash
# Installs every Debian 12 package that rgbdtrack's build, tests and GUI need.
# Idempotent: packages already present are left alone, and apt is not touched
# at all when nothing is missing.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config
  # LLVM's linker: links the ~100 test programs in a third of ld's time
  lld
  # core
  libopencv-dev libopencv-contrib-dev libeigen3-dev liblinear-dev libvlfeat-dev
  nlohmann-json3-dev libcli11-dev libspdlog-dev libpng-dev libjpeg-dev
  # GUI: Qt 5 Widgets, Charts, Svg; VTK 9 with its Qt widget (needs MPI's C headers)
  qtbase5-dev libqt5charts5-dev libqt5svg5-dev libvtk9-qt-dev libopenmpi-dev
  # tests and benchmarks; a virtual display, fonts and Mesa for GUI tests without a screen
  libgtest-dev libbenchmark-dev xvfb xauth fonts-dejavu-core libgl1-mesa-dri
  # the sanitizer build and the fuzz targets of tests/fuzz (clang's libFuzzer)
  clang libclang-rt-14-dev
  # the install tests (tests/install): cpack's Debian package and its computed
  # Depends, the desktop entry's validator, man to render the pages
  dpkg-dev desktop-file-utils man-db groff-base
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} packages are installed"
  exit 0
fi

echo "install_deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
