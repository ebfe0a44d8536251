# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# PVG::Interaction: the stroke style replayed from recorded events (no baseline), and a
# regression image of the hatched stroke overlay (../Data/Baseline/TestStrokeOverlay.png).
# Both render in a window: label "image" (run under an X server, xvfb-run).
vtk_add_test_cxx(PVGInteractionCxxTests interaction_tests
  TestInteractorStyleStroke.cxx,NO_VALID
  TestStrokeOverlay.cxx)
vtk_test_cxx_executable(PVGInteractionCxxTests interaction_tests)
foreach(test IN LISTS interaction_tests)
  get_filename_component(test_name "${test}" NAME_WE)
  set_tests_properties("PVG::InteractionCxx-${test_name}" PROPERTIES
    LABELS image SKIP_RETURN_CODE 125)
endforeach()
