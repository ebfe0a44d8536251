#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# Utilities/test.sh: install what is missing, build, and run every test under Xvfb.
#
# Arguments go to ctest, e.g. `Utilities/test.sh -L unit` or `-R Stroke`.
# Labels: unit, image, python, e2e.
#
# Utilities/test.sh --sanitize [--configure-only] [ctest arguments]: the same suite built with AddressSanitizer
# and UndefinedBehaviorSanitizer in its own folder (build-sanitize/, or
# $PVG_SANITIZE_BUILD_DIR); the first report fails the test that made it. Leak checking is
# off (VTK, ITK and Qt keep singletons to exit). Python tests run with the sanitizer
# runtimes preloaded (/usr/bin/python3 is not instrumented).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/pvg-environment.sh"

sanitize=0
if [ "${1:-}" = "--sanitize" ]; then
  sanitize=1
  shift
  PVG_BUILD_DIR=${PVG_SANITIZE_BUILD_DIR:-$PVG_SOURCE_DIR/build-sanitize}
fi

configure_only=0
if [ $sanitize -eq 1 ] && [ "${1:-}" = "--configure-only" ]; then
  configure_only=1 # .ci/run: configure build-sanitize/ to count its steps, build nothing
  shift
fi

pvg_install_packages
if [ $sanitize -eq 1 ]; then
  flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
  options=(-DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags"
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined"
    -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" -DPVG_BUILD_BENCHMARKS=OFF)
  if [ $configure_only -eq 1 ]; then
    [ -f "$PVG_BUILD_DIR/build.ninja" ] && exit 0
    exec cmake -S "$PVG_SOURCE_DIR" -B "$PVG_BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DPython3_EXECUTABLE=/usr/bin/python3 "${options[@]}"
  fi
  pvg_configure_and_build "${options[@]}"
  export ASAN_OPTIONS=detect_leaks=0:halt_on_error=1:detect_stack_use_after_return=0
  # GCC's UBSan writes to descriptor 2, which PVG's readers capture while they run
  # (QuietStderr): its reports go to files instead, printed (and failing the run) at the end.
  ubsan_logs="$PVG_BUILD_DIR/Testing/sanitizer-logs"
  rm -rf "$ubsan_logs" && mkdir -p "$ubsan_logs"
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:log_path=$ubsan_logs/ubsan
else
  pvg_configure_and_build
fi
pvg_fetch_cgal_demo_data || pvg_log "libcgal-demo's data could not be fetched: the liver tests will skip"
cd "$PVG_BUILD_DIR"
pvg_log "running tests"
if [ $sanitize -eq 0 ]; then
  # One X server for the whole run; rendering tests draw into it with Mesa llvmpipe.
  exec xvfb-run -a -s "-screen 0 1280x1024x24" \
    ctest --output-on-failure --timeout 300 -j "$PVG_JOBS" "$@"
fi
# Sanitized: everything but Python, then Python with the runtimes preloaded (the python
# label, or none when the arguments select other tests).
preload="$(gcc -print-file-name=libasan.so):$(gcc -print-file-name=libubsan.so)"
exec xvfb-run -a -s "-screen 0 1280x1024x24" bash -c '
  status=0
  ctest --output-on-failure --timeout 900 -j "$2" -LE python "${@:4}" || status=$?
  LD_PRELOAD="$3" ctest --output-on-failure --timeout 900 -j "$2" -L python "${@:4}" || status=$?
  for log in "$1"/ubsan.*; do
    [ -e "$log" ] || continue
    echo "[pvg] UndefinedBehaviorSanitizer report ($log):" >&2
    cat "$log" >&2
    status=1
  done
  exit $status' sanitize "$ubsan_logs" "$PVG_JOBS" "$preload" "$@"
