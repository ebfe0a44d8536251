#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# Headless demo: catch the brain of the default head MRI with the stroke shipped in Data/, and
# write the mask, the surface and pictures of both, under an X server of our own if needed.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/pvg-environment.sh"
out_dir=${PVG_DEMO_DIR:-$PVG_BUILD_DIR/demo}
mkdir -p "$out_dir"
pvg=$PVG_BUILD_DIR/bin/pvg
head=$("$pvg" locate KmeansTest_T1UCharRaw.nii.gz) || {
  pvg_log "the default head (Debian package insighttoolkit5-examples) is not installed"; exit 2; }
stroke=$PVG_SOURCE_DIR/Data/Strokes/head-brain-left.json
run=()
[ -z "${DISPLAY:-}" ] && run=(xvfb-run -a -s "-screen 0 1280x1024x24")

"${run[@]}" "$pvg" render "$head" --view left --png "$out_dir/head-left.png" \
  --camera-out "$out_dir/head-left.camera.json"
"${run[@]}" "$pvg" render "$head" --stroke "$stroke" --png "$out_dir/head-stroke.png"
"$pvg" catch "$head" --stroke "$stroke" --mask "$out_dir/brain-mask.nii.gz" \
  --surface "$out_dir/brain.vtp" --report "$out_dir/brain-report.json"
"${run[@]}" "$pvg" render "$head" --stroke "$stroke" --surface "$out_dir/brain.vtp" --fade 0.15 \
  --png "$out_dir/head-brain.png"

cat <<TXT
The volume catcher caught the brain of $head
from the stroke $stroke:
  the head from the left:      $out_dir/head-left.png (camera: $out_dir/head-left.camera.json)
  the stroke over it:          $out_dir/head-stroke.png
  the brain mask (NIfTI):      $out_dir/brain-mask.nii.gz
  the brain surface (VTP):     $out_dir/brain.vtp
  both in one picture:         $out_dir/head-brain.png
  figures and stage timings:   $out_dir/brain-report.json
TXT
