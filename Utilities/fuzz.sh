#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# Utilities/fuzz.sh TARGET SECONDS [libFuzzer options...]
#
# Builds PVG's libFuzzer targets (Testing/Fuzz) with clang, ASan and UBSan into their own
# folder (build-fuzz/, or $PVG_FUZZ_BUILD_DIR) and runs TARGET for SECONDS on a copy of its
# seed corpus (Testing/Fuzz/corpus/NAME for fuzz-NAME). Findings (crash-*, timeout-*, oom-*)
# land in build-fuzz/findings/TARGET. `Utilities/fuzz.sh list` lists the targets.
# The main build (build/) provides module headers and the libraries the targets link.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/pvg-environment.sh"

FUZZ_DIR=${PVG_FUZZ_BUILD_DIR:-$PVG_SOURCE_DIR/build-fuzz}
TARGETS=(fuzz-stroke fuzz-camera fuzz-contour-stack fuzz-sketch-script fuzz-preset
  fuzz-volume-nii fuzz-volume-nii-gz fuzz-volume-nrrd fuzz-volume-mha fuzz-volume-vti
  fuzz-volume-vtk fuzz-volume-slc fuzz-mesh-ply fuzz-mesh-obj fuzz-mesh-off fuzz-mesh-stl
  fuzz-mesh-vtp)

if [ "${1:-}" = "list" ]; then
  printf '%s\n' "${TARGETS[@]}"
  exit 0
fi
if [ $# -lt 2 ]; then
  echo "usage: Utilities/fuzz.sh TARGET SECONDS [libFuzzer options...]   (Utilities/fuzz.sh list)" >&2
  exit 2
fi
target=$1
seconds=$2
shift 2
if ! printf '%s\n' "${TARGETS[@]}" | grep -qx -- "$target"; then
  echo "fuzz.sh: unknown target '$target' (Utilities/fuzz.sh list)" >&2
  exit 2
fi

# The main build's libraries the targets link against.
if [ ! -f "$PVG_BUILD_DIR/build.ninja" ]; then
  pvg_configure_and_build
else
  cmake --build "$PVG_BUILD_DIR" --parallel "$PVG_JOBS" --target Core Rendering Topology Sketch
fi
export CCACHE_DIR=${CCACHE_DIR:-$HOME/.cache/ccache} CCACHE_BASEDIR=$PVG_SOURCE_DIR CCACHE_NOHASHDIR=1
if [ ! -f "$FUZZ_DIR/build.ninja" ]; then
  pvg_log "configuring the fuzz targets in $FUZZ_DIR"
  CC=clang CXX=clang++ cmake -S "$PVG_SOURCE_DIR/Testing/Fuzz" -B "$FUZZ_DIR" -G Ninja \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPVG_MAIN_BUILD_DIR="$PVG_BUILD_DIR" \
    -DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache
fi
cmake --build "$FUZZ_DIR" --parallel "$PVG_JOBS" --target "$target"

seeds="$PVG_SOURCE_DIR/Testing/Fuzz/corpus/${target#fuzz-}"
corpus="$FUZZ_DIR/corpus/$target"
findings="$FUZZ_DIR/findings/$target"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
mkdir -p "$corpus" "$findings"
pvg_log "fuzzing $target for $seconds s (corpus $corpus, seeds $seeds)"
# Leaks are not findings here: VTK and ITK keep singletons to the end of the process.
# -rss_limit_mb and -timeout are the acceptance bounds of issue 9 (4 GB, 20 s an input).
PVG_FUZZ_SCRATCH=$scratch ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  "$FUZZ_DIR/$target" -max_total_time="$seconds" -rss_limit_mb=4096 -timeout=20 \
  -print_final_stats=1 -artifact_prefix="$findings/" "$@" "$corpus" "$seeds"
