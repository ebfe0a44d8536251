#!/usr/bin/env bash
# Headless demo: render the default head MRI from the left to a PNG under an X server of our own.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/pvg-environment.sh"
out_dir=${PVG_DEMO_DIR:-$PVG_BUILD_DIR/demo}
mkdir -p "$out_dir"
head=$("$PVG_BUILD_DIR/bin/pvg" locate KmeansTest_T1UCharRaw.nii.gz) || {
  pvg_log "the default head (insighttoolkit5-examples) is not installed"; exit 2; }
run=()
[ -z "${DISPLAY:-}" ] && run=(xvfb-run -a -s "-screen 0 1280x1024x24")
"${run[@]}" "$PVG_BUILD_DIR/bin/pvg" render "$head" --view left --size 800x600 \
  --png "$out_dir/head-left.png" --camera-out "$out_dir/head-left.camera.json"
echo "wrote $out_dir/head-left.png (camera: $out_dir/head-left.camera.json)"
