#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# Utilities/benchmark.sh: build and run PVG's benchmarks (Google Benchmark), one process per
# benchmark so that each one's peak memory is its own; JSON to build/benchmarks/*.json.
# Arguments go to every run (e.g. --benchmark_repetitions=5).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/pvg-environment.sh"
pvg_install_packages
pvg_configure_and_build
out=$PVG_BUILD_DIR/benchmarks
mkdir -p "$out"
bench=$PVG_BUILD_DIR/bin/pvg-benchmarks
for name in $("$bench" --benchmark_list_tests); do
  file=$out/$(echo "$name" | tr '/:' '__').json
  pvg_log "$name"
  "$bench" --benchmark_filter="^${name}\$" --benchmark_out="$file" --benchmark_out_format=json "$@"
done
pvg_log "results in $out"
