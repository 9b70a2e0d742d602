#!/usr/bin/env bash
# Shared by run.sh and test.sh: install missing Debian packages, configure and build into build/.
# Idempotent: installs only what is missing and rebuilds only what changed.
set -euo pipefail

ISR_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ISR_BUILD="${ISR_BUILD:-$ISR_ROOT/build}"

# Debian 12 packages that make find_package(ParaView), VTK programs, plugins, pvpython, pvbatch
# and MPI work, plus what the tests use. Never libvtk9-dev: it conflicts with paraview-dev.
ISR_PACKAGES=(
  build-essential cmake git pkg-config
  paraview paraview-dev python3-paraview
  qtbase5-dev libqt5svg5-dev qttools5-dev libqt5x11extras5-dev qtxmlpatterns5-dev-tools libqt5opengl5-dev
  xvfb xauth
  libxml2-dev libutfcpp-dev libexpat1-dev libfreetype6-dev
  libgl-dev libgl1-mesa-dev libglew-dev libglu1-mesa-dev libgl2ps-dev
  libhdf5-mpi-dev libjpeg-dev libjsoncpp-dev liblz4-dev libpng-dev libtiff-dev libx11-dev libxt-dev zlib1g-dev
  mpi-default-dev libdouble-conversion-dev libeigen3-dev libtheora-dev libpython3-dev libtbb-dev
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
  libnetcdf-dev libnetcdf-cxx-legacy-dev libgdal-dev
  libgtest-dev libembree-dev
  clang libclang-rt-14-dev
)

isr_missing_packages() {
  local missing=()
  local package
  for package in "${ISR_PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$package")
    fi
  done
  echo "${missing[@]:-}"
}

isr_install_packages() {
  local missing
  missing="$(isr_missing_packages)"
  if [ -z "$missing" ]; then
    return 0
  fi
  if [ "$(id -u)" -ne 0 ]; then
    echo "error: these Debian packages are missing and installing them needs root:" >&2
    echo "  $missing" >&2
    echo "run as root, or: sudo apt-get install --no-install-recommends $missing" >&2
    exit 1
  fi
  echo "==> installing Debian packages: $missing"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  # shellcheck disable=SC2086
  apt-get install -y -q --no-install-recommends $missing
}

isr_build() {
  local extra=("$@")
  if [ ! -f "$ISR_BUILD/CMakeCache.txt" ] || [ ${#extra[@]} -gt 0 ]; then
    echo "==> configuring $ISR_BUILD"
    cmake -S "$ISR_ROOT" -B "$ISR_BUILD" -DCMAKE_BUILD_TYPE=Release "${extra[@]}"
  fi
  echo "==> building"
  cmake --build "$ISR_BUILD" -j2
}

# Runs a command with an X display: the current one, or a virtual one from Xvfb.
isr_with_display() {
  if [ -n "${DISPLAY:-}" ]; then
    "$@"
  else
    xvfb-run -a -s "-screen 0 1920x1080x24" "$@"
  fi
}
