#!/usr/bin/env bash
# Utilities/test.sh: install what is missing, build, and run every test under Xvfb.
#
# Arguments go to ctest, e.g. `Utilities/test.sh -L unit` or `-R Stroke`.
# Labels: unit, image, python, e2e.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/pvg-environment.sh"
pvg_install_packages
pvg_configure_and_build
pvg_fetch_cgal_demo_data || pvg_log "libcgal-demo's data could not be fetched: the liver tests will skip"
cd "$PVG_BUILD_DIR"
pvg_log "running tests"
# One X server for the whole run; rendering tests draw into it with Mesa llvmpipe.
exec xvfb-run -a -s "-screen 0 1280x1024x24" \
  ctest --output-on-failure --timeout 300 -j "$PVG_JOBS" "$@"
