# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# PVG::Cutting: unit tests of the cores (GoogleTest, label "unit"): solids, swept strokes, cuts
# of cubes, tori, a U shape, nested and chained cuts, bad input; the shared bunny and pepper
# (skipped when ../shared/data is absent).
# Test meshes (cube, sphere, torus, U prism), strokes and cap measures; also used by the benchmark.
add_library(PVGCuttingTestSupport STATIC pvgCuttingTestMeshes.cxx)
target_link_libraries(PVGCuttingTestSupport PUBLIC PVG::Cutting PVG::Core
  VTK::CommonDataModel VTK::IOPLY)
target_include_directories(PVGCuttingTestSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")

add_executable(PVGCuttingUnitTests
  TestMeshCut.cxx
  TestSolidMesh.cxx)
target_link_libraries(PVGCuttingUnitTests PRIVATE PVGCuttingTestSupport
  GTest::gtest GTest::gtest_main)
gtest_discover_tests(PVGCuttingUnitTests
  TEST_PREFIX "Cutting."
  DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS unit TIMEOUT 300)

# Not a test: renders the picture of Documentation/cutting.md (it was made with it).
add_executable(pvg-cutting-pictures pvgCuttingPicturesTool.cxx)
target_link_libraries(pvg-cutting-pictures PRIVATE PVGCuttingTestSupport
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::IOImage VTK::InteractionStyle)
vtk_module_autoinit(TARGETS pvg-cutting-pictures MODULES VTK::RenderingOpenGL2
  VTK::InteractionStyle)
