#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# Utilities/fuzz.sh TARGET SECONDS [libFuzzer options...]
# Utilities/fuzz.sh campaign RUNS SECONDS [TARGET...]: every target (or those named) in turn,
#   each until RUNS executions or SECONDS, whichever comes first, one core at a time; prints
#   one Markdown table row a target (executions, exec/s, peak RSS, result) to stdout and keeps
#   each run's log in build-fuzz/logs/TARGET.log.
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
  fuzz-knife-script fuzz-illustration-model
  fuzz-volume-nii fuzz-volume-nii-gz fuzz-volume-nrrd fuzz-volume-mha fuzz-volume-vti
  fuzz-volume-vtk fuzz-volume-slc fuzz-mesh-ply fuzz-mesh-obj fuzz-mesh-off fuzz-mesh-stl
  fuzz-mesh-vtp)

# The main build's libraries the targets link against, then the targets named.
build_targets() {
  if [ ! -f "$PVG_BUILD_DIR/build.ninja" ]; then
    pvg_configure_and_build
  else
    cmake --build "$PVG_BUILD_DIR" --parallel "$PVG_JOBS" --target Core Rendering Topology Sketch Knife Illustration
  fi
  export CCACHE_DIR=${CCACHE_DIR:-$HOME/.cache/ccache} CCACHE_BASEDIR=$PVG_SOURCE_DIR CCACHE_NOHASHDIR=1
  if [ ! -f "$FUZZ_DIR/build.ninja" ]; then
    pvg_log "configuring the fuzz targets in $FUZZ_DIR"
    CC=clang CXX=clang++ cmake -S "$PVG_SOURCE_DIR/Testing/Fuzz" -B "$FUZZ_DIR" -G Ninja \
      -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPVG_MAIN_BUILD_DIR="$PVG_BUILD_DIR" \
      -DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache
  fi
  cmake --build "$FUZZ_DIR" --parallel "$PVG_JOBS" --target "$@"
}

if [ "${1:-}" = "list" ]; then
  printf '%s\n' "${TARGETS[@]}"
  exit 0
fi
if [ "${1:-}" = "campaign" ]; then
  if [ $# -lt 3 ]; then
    echo "usage: Utilities/fuzz.sh campaign RUNS SECONDS [TARGET...]" >&2
    exit 2
  fi
  runs=$2
  seconds=$3
  shift 3
  chosen=("$@")
  [ ${#chosen[@]} -eq 0 ] && chosen=("${TARGETS[@]}")
  mkdir -p "$FUZZ_DIR/logs"
  [ "${PVG_FUZZ_BUILT:-0}" = "1" ] || build_targets "${chosen[@]}" >&2
  echo "| target | executions | exec/s | peak RSS | result |"
  echo "|---|---|---|---|---|"
  for target in "${chosen[@]}"; do
    log="$FUZZ_DIR/logs/$target.log"
    status=0
    PVG_FUZZ_BUILT=1 "$0" "$target" "$seconds" -runs="$runs" >"$log" 2>&1 || status=$?
    stat() { sed -n "s/^stat::$1: *//p" "$log" | tail -1 || true; }
    if [ $status -eq 0 ]; then
      result=clean
    else
      artifact=$(grep -o "Test unit written to [^ ]*" "$log" | tail -1 | sed "s/Test unit written to //" || true)
      result="**exit $status** ${artifact:-see $log}"
    fi
    echo "| \`$target\` | $(stat number_of_executed_units) | $(stat average_exec_per_sec) | $(stat peak_rss_mb) MB | $result |"
  done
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

[ "${PVG_FUZZ_BUILT:-0}" = "1" ] || build_targets "$target"

seeds="$PVG_SOURCE_DIR/Testing/Fuzz/corpus/${target#fuzz-}"
corpus="$FUZZ_DIR/corpus/$target"
findings="$FUZZ_DIR/findings/$target"
# The file a reader target rewrites every run lives in memory (tmpfs), not on the disk.
scratch=$(mktemp -d "${PVG_FUZZ_SCRATCH_ROOT:-/dev/shm}/pvg-fuzz.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
mkdir -p "$corpus" "$findings"
pvg_log "fuzzing $target for $seconds s (corpus $corpus, seeds $seeds)"
# Leaks are not findings here: VTK and ITK keep singletons to the end of the process.
# -rss_limit_mb and -timeout are the acceptance bounds of issue 9 (4 GB, 20 s an input).
PVG_FUZZ_SCRATCH=$scratch ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  "$FUZZ_DIR/$target" -max_total_time="$seconds" -rss_limit_mb=4096 -timeout=20 \
  -print_final_stats=1 -artifact_prefix="$findings/" "$@" "$corpus" "$seeds"
