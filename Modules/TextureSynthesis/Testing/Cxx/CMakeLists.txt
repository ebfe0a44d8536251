# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# PVG::TextureSynthesis tests (GoogleTest): the cores on synthetic images ("unit"), and the
# acceptance measures on real textures (gimp-data patterns, the ITK example cryosection).
add_library(PVGTextureSynthesisTestSupport STATIC pvgSynthesisTestImages.cxx)
target_link_libraries(PVGTextureSynthesisTestSupport PUBLIC PVG::TextureSynthesis PVG::Core)
target_include_directories(PVGTextureSynthesisTestSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")

add_executable(PVGTextureSynthesisUnitTests
  TestFeatureTree.cxx
  TestGimpPattern.cxx
  TestSynthesisQuality.cxx
  TestTextureSynthesis.cxx
  TestTextureSynthesisFilter.cxx)
target_link_libraries(PVGTextureSynthesisUnitTests PRIVATE PVG::TextureSynthesis PVG::Core
  PVGTextureSynthesisTestSupport VTK::CommonCore VTK::CommonDataModel GTest::gtest GTest::gtest_main)
gtest_discover_tests(PVGTextureSynthesisUnitTests
  TEST_PREFIX "TextureSynthesis."
  DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS unit)

add_executable(PVGTextureSynthesisRealTests TestSynthesisRealTextures.cxx)
target_link_libraries(PVGTextureSynthesisRealTests PRIVATE PVG::TextureSynthesis PVG::Core
  PVGTextureSynthesisTestSupport VTK::CommonCore GTest::gtest GTest::gtest_main)
gtest_discover_tests(PVGTextureSynthesisRealTests
  TEST_PREFIX "TextureSynthesisReal."
  DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS unit TIMEOUT 300)

# Not a test: prints the quality table of Documentation/texture-synthesis.md over every pattern.
add_executable(pvg-synthesis-evaluation pvgSynthesisEvaluation.cxx)
target_link_libraries(pvg-synthesis-evaluation PRIVATE PVG::TextureSynthesis PVG::Core
  PVGTextureSynthesisTestSupport VTK::CommonCore)
