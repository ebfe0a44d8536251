#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# Utilities/run.sh: install what is missing, build, and start PVG.
#
# With a display: pvg-studio on the default data set (the ITK example T1 head MRI).
# Without one: the headless demo renders that head to a PNG and prints where it wrote it.
# Arguments are passed to pvg-studio (for example a volume to open instead of the head).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/pvg-environment.sh"
pvg_install_packages
pvg_configure_and_build

if [ -n "${DISPLAY:-}" ] && [ -x "$PVG_BUILD_DIR/bin/pvg-studio" ]; then
  pvg_log "starting pvg-studio"
  exec "$PVG_BUILD_DIR/bin/pvg-studio" "$@"
fi

pvg_log "no display: running the headless demo"
exec "$PVG_SOURCE_DIR/Utilities/headless-demo.sh" "$@"
