# CLI end-to-end tests (label e2e) are added by the command files' owners.

# pvg-studio --screenshot on the default head: the VTK frame is inside the grabbed window.
if(TARGET pvg-studio)
  add_test(NAME e2e.studio.screenshot
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_studio_screenshot.py)
  set_tests_properties(e2e.studio.screenshot PROPERTIES
    LABELS e2e
    TIMEOUT 300
    ENVIRONMENT "PVG_STUDIO_BIN=$<TARGET_FILE:pvg-studio>;QT_QPA_PLATFORM=xcb;PVG_TEST_TMP=${PROJECT_BINARY_DIR}/Testing/Temporary")
endif()

# pvg info / pvg locate: JSON on the head and a mesh; bad files exit 2 with one line.
add_test(NAME e2e.cli.info
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_info.py)
set_tests_properties(e2e.cli.info PROPERTIES
  LABELS e2e
  TIMEOUT 300
  ENVIRONMENT "PVG_BIN=$<TARGET_FILE:pvg>;PVG_TEST_TMP=${PROJECT_BINARY_DIR}/Testing/Temporary")

# pvg catch: the brain of the ITK head from Data/Strokes; correction strokes; bad input.
add_test(NAME e2e.cli.catch
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_catch.py)
set_tests_properties(e2e.cli.catch PROPERTIES
  LABELS e2e
  TIMEOUT 300
  ENVIRONMENT "PVG_BIN=$<TARGET_FILE:pvg>;PVG_SOURCE_DIR=${PROJECT_SOURCE_DIR};PVG_TEST_TMP=${PROJECT_BINARY_DIR}/Testing/Temporary")

# pvg-studio's volume catcher: a stroke file replayed over the default head shows the brain in
# red beside the catcher's panel; bad strokes exit 2 with one line.
if(TARGET pvg-studio)
  add_test(NAME e2e.studio.catcher
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_studio_catcher.py)
  set_tests_properties(e2e.studio.catcher PROPERTIES
    LABELS e2e
    TIMEOUT 600
    ENVIRONMENT "PVG_STUDIO_BIN=$<TARGET_FILE:pvg-studio>;QT_QPA_PLATFORM=xcb;PVG_TEST_TMP=${PROJECT_BINARY_DIR}/Testing/Temporary")
endif()

# pvg render: the head is visible; --camera-out reproduces the image; bad input exits 2.
add_test(NAME e2e.cli.render
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_render.py)
set_tests_properties(e2e.cli.render PROPERTIES
  LABELS e2e
  TIMEOUT 300
  ENVIRONMENT "PVG_BIN=$<TARGET_FILE:pvg>;PVG_TEST_TMP=${PROJECT_BINARY_DIR}/Testing/Temporary")

# pvg topology: the shipped contour stacks (counts, ranking, report, mesh, another choice),
# the CGAL liver label map cut every 8 mm (skipped when absent), bad input.
add_test(NAME e2e.cli.topology
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_topology.py)
set_tests_properties(e2e.cli.topology PROPERTIES
  LABELS e2e
  TIMEOUT 300
  ENVIRONMENT "PVG_BIN=$<TARGET_FILE:pvg>;PVG_SOURCE_DIR=${PROJECT_SOURCE_DIR};PVG_TEST_TMP=${PROJECT_BINARY_DIR}/Testing/Temporary;PVG_CGAL_DEMO_DATA=${PROJECT_BINARY_DIR}/ExternalData/cgal-demo")

# pvg sketch: the example scripts of Data/Sketch (torus, hollow sphere, tube, extrusions),
# undo, and bad input.
add_test(NAME e2e.cli.sketch
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_sketch.py)
set_tests_properties(e2e.cli.sketch PROPERTIES
  LABELS e2e
  TIMEOUT 300
  ENVIRONMENT "PVG_BIN=$<TARGET_FILE:pvg>;PVG_SOURCE_DIR=${PROJECT_SOURCE_DIR};PVG_TEST_TMP=${PROJECT_BINARY_DIR}/Testing/Temporary")

# pvg-studio's contour topology: a shipped stack shows its smoothed mesh and a strip of distinct
# candidate previews; --choose shows another; a bad stack exits 2 with one line.
if(TARGET pvg-studio)
  add_test(NAME e2e.studio.topology
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_studio_topology.py)
  set_tests_properties(e2e.studio.topology PROPERTIES
    LABELS e2e
    TIMEOUT 300
    ENVIRONMENT "PVG_STUDIO_BIN=$<TARGET_FILE:pvg-studio>;QT_QPA_PLATFORM=xcb;PVG_SOURCE_DIR=${PROJECT_SOURCE_DIR};PVG_TEST_TMP=${PROJECT_BINARY_DIR}/Testing/Temporary")
endif()

# pvg-studio's sketch workflow: a shipped script replays into the view (the torus with its hole);
# the script it records replays with pvg sketch to the same surface; a bad script exits 2.
if(TARGET pvg-studio)
  add_test(NAME e2e.studio.sketch
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_studio_sketch.py)
  set_tests_properties(e2e.studio.sketch PROPERTIES
    LABELS e2e
    TIMEOUT 300
    ENVIRONMENT "PVG_STUDIO_BIN=$<TARGET_FILE:pvg-studio>;PVG_BIN=$<TARGET_FILE:pvg>;QT_QPA_PLATFORM=xcb;PVG_SOURCE_DIR=${PROJECT_SOURCE_DIR};PVG_TEST_TMP=${PROJECT_BINARY_DIR}/Testing/Temporary")
endif()
