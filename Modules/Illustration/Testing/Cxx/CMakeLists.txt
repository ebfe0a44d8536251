# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# PVG::Illustration: unit tests of the cores (GoogleTest, label "unit"): thin-plate fields, the
# model file and its errors, the section grid against a point-in-mesh test, synthesis of nested
# models (determinism, source maps, labels, layered faithfulness, isotropic quality).
# Test models written on the fly (nested spheres, images); also used by the benchmark.
add_library(PVGIllustrationTestSupport STATIC pvgIllustrationTestModels.cxx)
target_link_libraries(PVGIllustrationTestSupport PUBLIC PVG::Illustration PVG::Cutting PVG::Core
  PVG::TextureSynthesis PVGCuttingTestSupport VTK::CommonDataModel VTK::IOImage)
target_include_directories(PVGIllustrationTestSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")

add_executable(PVGIllustrationUnitTests
  TestThinPlate.cxx
  TestIllustrationModel.cxx
  TestSectionGrid.cxx
  TestIllustrationSection.cxx
  TestIllustrationPatch.cxx
  TestOrientedSynthesis.cxx
  TestIllustrationExamples.cxx)
target_link_libraries(PVGIllustrationUnitTests PRIVATE PVGIllustrationTestSupport
  VTK::FiltersModeling VTK::CommonCore GTest::gtest GTest::gtest_main)
gtest_discover_tests(PVGIllustrationUnitTests
  TEST_PREFIX "Illustration."
  DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS unit TIMEOUT 300)

# The studio's Illustration workflow saves models and records scripts: the writer and the
# script format (GoogleTest, label "unit").
add_executable(PVGIllustrationWriterTests TestIllustrationModelWriter.cxx)
target_link_libraries(PVGIllustrationWriterTests PRIVATE PVGIllustrationTestSupport
  GTest::gtest GTest::gtest_main)
gtest_discover_tests(PVGIllustrationWriterTests
  TEST_PREFIX "Illustration."
  DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS unit TIMEOUT 120)

# Not a test: makes the meshes and strokes of Data/Illustration (they were made with it).
add_executable(pvg-illustration-examples pvgIllustrationExamples.cxx
  pvgIllustrationExampleMeshes.cxx)
target_link_libraries(pvg-illustration-examples PRIVATE PVGIllustrationTestSupport
  VTK::FiltersCore VTK::ImagingGeneral)

# Not a test: the quality table of Documentation/volumetric-illustration.md (every example model,
# strokes made from the shipped ones, held-out gimp-data patterns).
add_executable(pvg-illustration-quality pvgIllustrationQualityTool.cxx)
target_link_libraries(pvg-illustration-quality PRIVATE PVGIllustrationTestSupport)
