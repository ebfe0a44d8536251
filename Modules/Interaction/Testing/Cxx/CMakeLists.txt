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

# vtkPVGInteractorStyleKnife (GoogleTest, label "unit"; an offscreen window: run under Xvfb):
# synthesized interactor events recorded as the knife script the replay cuts with. The
# gestures come from PVG::Knife's test support (the scenarios of Data/Knife).
set(pvg_knife_test_support "${PROJECT_SOURCE_DIR}/Modules/Knife/Testing/Cxx")
add_executable(PVGInteractionKnifeTests
  TestInteractorStyleKnife.cxx
  "${pvg_knife_test_support}/pvgKnifeTestSupport.cxx")
target_link_libraries(PVGInteractionKnifeTests PRIVATE PVG::Interaction PVG::Knife PVG::Cutting
  PVGCuttingTestSupport VTK::RenderingOpenGL2 VTK::InteractionStyle GTest::gtest GTest::gtest_main)
vtk_module_autoinit(TARGETS PVGInteractionKnifeTests
  MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
target_include_directories(PVGInteractionKnifeTests PRIVATE "${pvg_knife_test_support}")
gtest_discover_tests(PVGInteractionKnifeTests
  TEST_PREFIX "Interaction."
  DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS unit TIMEOUT 300)
