# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# Sourced by run.sh, test.sh and benchmark.sh: installs what is missing, configures and builds.
#
# Everything PVG needs comes from Debian's packages by name. The build goes to build/ (or
# $PVG_BUILD_DIR) with ccache, so a second run only rebuilds what changed.

PVG_SOURCE_DIR=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
PVG_BUILD_DIR=${PVG_BUILD_DIR:-$PVG_SOURCE_DIR/build}
PVG_JOBS=${PVG_JOBS:-$(nproc 2>/dev/null || echo 2)}

# Build tools, libraries, rendering without a screen, and the real data sets tests read.
# CGAL needs GMP and MPFR for its exact kernels; Boost.Graph gives the max-flow of graph-cut
# seams; gimp-data's patterns are the real textures of the synthesis tests.
PVG_PACKAGES=(
  build-essential cmake ninja-build ccache pkg-config git
  libvtk9-dev python3-vtk9 python3-dev python3-numpy
  libinsighttoolkit5-dev libcgal-dev libeigen3-dev nlohmann-json3-dev
  qt6-base-dev libqt6opengl6-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth libgl1-mesa-dri mesa-utils
  insighttoolkit5-examples python-nibabel-doc
  libgmp-dev libmpfr-dev libboost-graph-dev
  gimp-data
  xdotool imagemagick
)

pvg_log() { printf '\033[1m[pvg]\033[0m %s\n' "$*" >&2; }

pvg_missing_packages() {
  local missing=() p
  for p in "${PVG_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] || printf '%s\n' "${missing[@]}"
}

pvg_install_packages() {
  local missing
  mapfile -t missing < <(pvg_missing_packages)
  [ ${#missing[@]} -eq 0 ] && return 0
  pvg_log "installing ${#missing[@]} Debian package(s): ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  # The package lists may be stale or absent on a fresh machine; refresh once when needed.
  if ! $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"; then
    $sudo apt-get update -q
    $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
  fi
}

pvg_configure_and_build() {
  export CCACHE_DIR=${CCACHE_DIR:-$HOME/.cache/ccache}
  # Share cache hits between build folders of one checkout (and clones at other paths).
  export CCACHE_BASEDIR=$PVG_SOURCE_DIR
  export CCACHE_NOHASHDIR=1
  if [ ! -f "$PVG_BUILD_DIR/build.ninja" ]; then
    pvg_log "configuring in $PVG_BUILD_DIR"
    cmake -S "$PVG_SOURCE_DIR" -B "$PVG_BUILD_DIR" -G Ninja \
      -DCMAKE_BUILD_TYPE=Release \
      -DPython3_EXECUTABLE=/usr/bin/python3 \
      "$@" || return 1
  fi
  pvg_log "building with $PVG_JOBS job(s)"
  cmake --build "$PVG_BUILD_DIR" --parallel "$PVG_JOBS"
}

# CGAL's demo images (liver.inr.gz for the contour topology tests), unpacked from Debian's
# libcgal-demo package into $PVG_BUILD_DIR/ExternalData/cgal-demo; the package is downloaded,
# not installed. Tests also look at $PVG_CGAL_DEMO_DATA.
pvg_fetch_cgal_demo_data() {
  local target="$PVG_BUILD_DIR/ExternalData/cgal-demo"
  [ -f "$target/liver.inr.gz" ] && return 0
  local work
  work=$(mktemp -d) || return 1
  pvg_log "fetching libcgal-demo's data into $target"
  (cd "$work" && apt-get download libcgal-demo >/dev/null && dpkg -x libcgal-demo_*.deb x \
    && tar xzf x/usr/share/doc/libcgal-dev/data.tar.gz data/images/liver.inr.gz) \
    && mkdir -p "$target" && mv "$work/data/images/liver.inr.gz" "$target/"
  local status=$?
  rm -rf "$work"
  return $status
}
