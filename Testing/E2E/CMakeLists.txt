# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# End-to-end tests (label e2e): Python unittest scripts run with /usr/bin/python3, driving the
# built `pvg` and `pvg-studio`. Every script gets the same environment: the binaries, the
# source tree (for Data/), a scratch folder, the fetched CGAL demo data, Qt's xcb platform.
function(pvg_add_e2e_test name script)
  cmake_parse_arguments(PARSE_ARGV 2 arg "STUDIO" "TIMEOUT" "")
  if(arg_STUDIO AND NOT TARGET pvg-studio)
    return()
  endif()
  if(NOT arg_TIMEOUT)
    set(arg_TIMEOUT 300)
  endif()
  set(environment
    "PVG_BIN=$<TARGET_FILE:pvg>"
    "PVG_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "PVG_TEST_TMP=${PROJECT_BINARY_DIR}/Testing/Temporary"
    "PVG_CGAL_DEMO_DATA=${PROJECT_BINARY_DIR}/ExternalData/cgal-demo"
    "QT_QPA_PLATFORM=xcb")
  if(TARGET pvg-studio)
    list(APPEND environment "PVG_STUDIO_BIN=$<TARGET_FILE:pvg-studio>")
  endif()
  add_test(NAME "${name}" COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/${script}")
  set_tests_properties("${name}" PROPERTIES
    LABELS e2e
    TIMEOUT ${arg_TIMEOUT}
    ENVIRONMENT "${environment}")
endfunction()

# pvg info / pvg locate: JSON on the head and a mesh; bad files exit 2 with one line.
pvg_add_e2e_test(e2e.cli.info test_cli_info.py)
# pvg render: the head is visible; --camera-out reproduces the image; bad input exits 2.
pvg_add_e2e_test(e2e.cli.render test_cli_render.py)
# pvg catch: the brain of the ITK head from Data/Strokes; correction strokes; bad input.
pvg_add_e2e_test(e2e.cli.catch test_cli_catch.py)
# pvg topology: the shipped contour stacks (counts, ranking, report, mesh, another choice),
# the CGAL liver label map cut every 8 mm (skipped when absent), bad input.
pvg_add_e2e_test(e2e.cli.topology test_cli_topology.py)
# Meshes for a volume in its patient frame: --space lps (default), ras, data; render maps back.
pvg_add_e2e_test(e2e.cli.space test_cli_space.py)
# pvg sketch: the example scripts of Data/Sketch (torus, hollow sphere, tube, extrusions),
# undo, and bad input.
pvg_add_e2e_test(e2e.cli.sketch test_cli_sketch.py)
# Nothing crashes, nothing is lost: bad inputs of every kind exit 2 with one line, quickly;
# outputs naming inputs are refused; a full disk commits nothing; stale temporaries go.
pvg_add_e2e_test(e2e.cli.reliability test_cli_reliability.py TIMEOUT 300)

# pvg-studio --screenshot on the default head: the VTK frame is inside the grabbed window.
pvg_add_e2e_test(e2e.studio.screenshot test_studio_screenshot.py STUDIO)
# The volume catcher: a stroke file replayed over the default head shows the brain in red
# beside the catcher's panel; bad strokes exit 2 with one line.
pvg_add_e2e_test(e2e.studio.catcher test_studio_catcher.py STUDIO TIMEOUT 600)
# Contour topology: a shipped stack shows its smoothed mesh and a strip of distinct candidate
# previews; --choose shows another; a bad stack exits 2 with one line.
pvg_add_e2e_test(e2e.studio.topology test_studio_topology.py STUDIO)
# The registry: a test-only workflow (pvg-studio-test) is in --help and opens with --workflow
# test-cube --screenshot; workflow options select their workflow; unknown ones exit 2.
pvg_add_e2e_test(e2e.studio.registry test_studio_registry.py STUDIO)
# Autosave and recovery: a catch autosaved, the studio killed with SIGKILL, --restore shows it.
pvg_add_e2e_test(e2e.studio.session test_studio_session.py STUDIO TIMEOUT 400)
# Responsiveness (a benchmark, not a timed assertion): a stroke replayed as mouse events on the
# default head, every move kept, the result shown, the times written as JSON.
pvg_add_e2e_test(e2e.studio.responsiveness test_studio_responsiveness.py STUDIO TIMEOUT 300)
# Sketch: a shipped script replays into the view (the torus with its hole); the script it
# records replays with pvg sketch to the same surface; a bad script exits 2.
pvg_add_e2e_test(e2e.studio.sketch test_studio_sketch.py STUDIO)
# pvg synthesize: a GIMP pattern and the ITK cryosection (exact copies, same seed same bytes,
# the coarse preview, quality against the exemplar), bad input.
pvg_add_e2e_test(e2e.cli.synthesize test_cli_synthesize.py)
# pvg cut: the shared pepper and bunny (holes closed) cut by a stroke; bad input.
pvg_add_e2e_test(e2e.cli.cut test_cli_cut.py)
# pvg illustrate: the shipped egg model cut (section, pieces, source map, report agree; same bytes
# twice; coarse preview; opened model and reference cube pictures); bad input exits 2.
pvg_add_e2e_test(e2e.cli.illustrate test_cli_illustrate.py)
# pvg knife: the Data/Knife scripts replayed (the shared pepper peeled; the sphere sliced,
# peeled, flapped, cut by a stroke); bad input (open, non-manifold, never touching, malformed).
pvg_add_e2e_test(e2e.cli.knife test_cli_knife.py)
# pvg knife on the Data/Knife examples with textured caps (the kiwi illustration model sliced
# and flapped; the brain caught from the default head with its MRI on the cap; the pepper) and
# the game's target presets; bad cap options.
pvg_add_e2e_test(e2e.cli.knife-examples test_cli_knife_examples.py)
# pvg synthesize --method patch and pvg stitch: no resampling (the ISI's colours are its source
# pixels'), a curvy field followed, two crops stitched, bad input (gimp-data patterns).
pvg_add_e2e_test(e2e.cli.distorted-synthesis test_cli_distorted_synthesis.py)
# pvg-studio's Illustration workflow: a replayed cut gives pvg illustrate's section; a modeling
# script saves a model pvg illustrate opens; bad scripts and models exit 2 with one line.
pvg_add_e2e_test(e2e.studio.illustration test_studio_illustration.py STUDIO TIMEOUT 600)
