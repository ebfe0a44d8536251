# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# PVG::Knife: unit tests of the cores (GoogleTest, label "unit"): the script format, the knife
# frame and view, the depth image and its distance transform, knife paths (normal, skin peel,
# finishing), stroke and knife cuts of a sphere and the shared pepper, deformation, bad input.
# (The interactor style's test moved with the style to PVG::Interaction.)
# Test meshes come from PVG::Cutting's test support (cube, sphere, torus, PLY reader).
add_executable(PVGKnifeUnitTests
  TestKnifeScript.cxx
  TestKnifeImage.cxx
  TestKnifePath.cxx
  TestKnifeSession.cxx
  TestKnifeGame.cxx
  TestKnifeCapTexture.cxx
  TestKnifeTarget.cxx
  TestKnifeIllustration.cxx
  pvgKnifeTestSupport.cxx)
target_link_libraries(PVGKnifeUnitTests PRIVATE PVG::Knife PVG::Cutting PVGCuttingTestSupport
  VTK::RenderingOpenGL2 VTK::InteractionStyle GTest::gtest GTest::gtest_main)
vtk_module_autoinit(TARGETS PVGKnifeUnitTests MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
target_include_directories(PVGKnifeUnitTests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
gtest_discover_tests(PVGKnifeUnitTests
  TEST_PREFIX "Knife."
  DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS unit TIMEOUT 300)

# Not a test: writes Data/Knife (the sphere and the example scripts were made with it).
add_executable(pvg-knife-scripts pvgKnifeScriptsTool.cxx pvgKnifeTestSupport.cxx)
target_link_libraries(pvg-knife-scripts PRIVATE PVG::Knife PVGCuttingTestSupport)
target_include_directories(pvg-knife-scripts PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
