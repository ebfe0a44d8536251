# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# PVG::Segmentation tests (GoogleTest): algorithm cores ("unit") and the catcher on real heads.
add_library(PVGSegmentationTestSupport STATIC pvgOutlineStroke.cxx pvgEvaluationViews.cxx)
target_link_libraries(PVGSegmentationTestSupport PUBLIC PVG::Core PVG::Rendering
  VTK::CommonDataModel VTK::FiltersCore VTK::FiltersGeneral VTK::ImagingCore)
target_include_directories(PVGSegmentationTestSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")

add_executable(PVGSegmentationUnitTests
  TestDepthPath.cxx
  TestMaskMorphology.cxx
  TestRegionMerging.cxx
  TestStrokeConstraints.cxx)
target_link_libraries(PVGSegmentationUnitTests PRIVATE PVG::Segmentation PVG::Core
  GTest::gtest GTest::gtest_main)
gtest_discover_tests(PVGSegmentationUnitTests
  TEST_PREFIX "Segmentation."
  DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS unit)

add_executable(PVGVolumeCatcherTests TestVolumeCatcher.cxx TestCatcherAcceptance.cxx)
target_link_libraries(PVGVolumeCatcherTests PRIVATE PVG::Segmentation PVG::Core
  PVGSegmentationTestSupport VTK::ImagingMorphological GTest::gtest GTest::gtest_main)
gtest_discover_tests(PVGVolumeCatcherTests
  TEST_PREFIX "Catcher."
  DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS unit TIMEOUT 300)

# Not a test: prints the evaluation tables of Documentation/volume-catcher.md.
add_executable(pvg-catcher-evaluation pvgCatcherEvaluation.cxx)
target_link_libraries(pvg-catcher-evaluation PRIVATE PVG::Segmentation PVG::Core PVG::Rendering
  PVGSegmentationTestSupport)

# Not a test: writes outline strokes (Data/Strokes was made with it).
add_executable(pvg-outline-stroke pvgOutlineStrokeTool.cxx)
target_link_libraries(pvg-outline-stroke PRIVATE PVG::Core PVG::Rendering PVGSegmentationTestSupport)
