# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# PVG::Rendering: unit tests (GoogleTest, label "unit") and regression image tests
# (vtkRegressionTestImage against ../Data/Baseline/<Test>.png, label "image").
add_executable(PVGRenderingUnitTests
  TestAnatomicalView.cxx
  TestTransferFunctionPreset.cxx)
target_link_libraries(PVGRenderingUnitTests PRIVATE PVG::Rendering PVG::Core
  VTK::CommonCore VTK::RenderingCore VTK::RenderingVolume GTest::gtest GTest::gtest_main)
gtest_discover_tests(PVGRenderingUnitTests
  TEST_PREFIX "Rendering."
  DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS unit)

vtk_add_test_cxx(PVGRenderingCxxTests image_tests
  TestVolumeScenePhantom.cxx
  TestVolumeSceneHead.cxx)
vtk_test_cxx_executable(PVGRenderingCxxTests image_tests)
foreach(test IN LISTS image_tests)
  get_filename_component(test_name "${test}" NAME_WE)
  set_tests_properties("PVG::RenderingCxx-${test_name}" PROPERTIES
    LABELS image SKIP_RETURN_CODE 125)
endforeach()
