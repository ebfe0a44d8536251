# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# PVG::Sketch: unit tests (GoogleTest, label "unit").
add_library(PVGSketchTestSupport STATIC pvgSketchStrokes.cxx)
target_link_libraries(PVGSketchTestSupport PUBLIC PVG::Sketch PVG::Core)
target_include_directories(PVGSketchTestSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")

add_executable(PVGSketchUnitTests
  TestFeatureLines.cxx
  TestSketchBricks.cxx
  TestSketchGestures.cxx
  TestSketchGrid.cxx
  TestSketchOperations.cxx
  TestSketchPending.cxx
  TestSketchScript.cxx
  TestSketchShading.cxx)
target_link_libraries(PVGSketchUnitTests PRIVATE PVG::Sketch PVG::Core PVGSketchTestSupport
  VTK::CommonDataModel VTK::FiltersCore VTK::RenderingCore VTK::RenderingOpenGL2 GTest::gtest GTest::gtest_main)
vtk_module_autoinit(TARGETS PVGSketchUnitTests MODULES VTK::RenderingOpenGL2)
target_compile_definitions(PVGSketchUnitTests PRIVATE "PVG_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
gtest_discover_tests(PVGSketchUnitTests
  TEST_PREFIX "Sketch."
  DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS unit TIMEOUT 300)

# Not a test: writes the example scripts of Data/Sketch (they were made with it).
add_executable(pvg-sketch-scripts pvgSketchScriptsTool.cxx)
target_link_libraries(pvg-sketch-scripts PRIVATE PVGSketchTestSupport)

# Regression images of the NPR display (vtkRegressionTestImage against
# ../Data/Baseline/<Test>.png, label "image").
vtk_add_test_cxx(PVGSketchCxxTests image_tests
  TestSketchNPRGeometry.cxx
  TestSketchNPRModel.cxx
  TestSketchNPRTorus.cxx
  TestSketchSmoothSphere.cxx)
vtk_test_cxx_executable(PVGSketchCxxTests image_tests)
target_link_libraries(PVGSketchCxxTests PRIVATE PVGSketchTestSupport VTK::RenderingOpenGL2)
target_compile_definitions(PVGSketchCxxTests PRIVATE "PVG_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
foreach(test IN LISTS image_tests)
  get_filename_component(test_name "${test}" NAME_WE)
  set_tests_properties("PVG::SketchCxx-${test_name}" PROPERTIES
    LABELS image SKIP_RETURN_CODE 125)
endforeach()
