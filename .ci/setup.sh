#!/usr/bin/env bash
# Installs what the project needs on Debian 12 (if missing) and builds it into ${BUILD_DIR:-build}.
# Used by Examples/run_demo.sh, Testing/run_tests.sh and .ci/run.
set -euo pipefail
cd "$(dirname "$0")/.."

# ParaView 5.11 with its VTK 9.2, Python and pvpython; the -dev packages its CMake files look for;
# Eigen; OpenMesh for remeshing; GLFW for the viewer; Xvfb for rendering tests; the build tools.
packages=(paraview paraview-dev python3-paraview libeigen3-dev libglfw3-dev xvfb xauth
  cmake ninja-build g++ libopenmpi-dev openmpi-bin libdouble-conversion-dev liblz4-dev liblzma-dev
  libexpat1-dev zlib1g-dev libpng-dev libjpeg-dev libtiff-dev libxml2-dev libglew-dev libx11-dev
  libgl-dev libfreetype-dev libutfcpp-dev libgl2ps-dev python3-numpy libopenmesh-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

build="${BUILD_DIR:-build}"
if [ ! -f "$build/build.ninja" ]; then
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3
fi
cmake --build "$build" -j "$(nproc)"
