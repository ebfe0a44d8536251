# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# PVG::DistortedSynthesis tests (GoogleTest): the cores on synthetic point sets and images
# ("unit"), the acceptance measures on real textures (gimp-data patterns; skipped when absent).
add_executable(PVGDistortedSynthesisUnitTests
  TestAlphaShape.cxx
  TestDistortionField.cxx
  TestGraphCut.cxx
  TestISISeam.cxx
  TestDistortedSynthesis.cxx)
target_link_libraries(PVGDistortedSynthesisUnitTests PRIVATE PVG::DistortedSynthesis
  PVG::TextureSynthesis PVG::Core GTest::gtest GTest::gtest_main)
gtest_discover_tests(PVGDistortedSynthesisUnitTests
  TEST_PREFIX "DistortedSynthesis."
  DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS unit)

add_executable(PVGDistortedSynthesisRealTests TestDistortedSynthesisReal.cxx)
target_link_libraries(PVGDistortedSynthesisRealTests PRIVATE PVG::DistortedSynthesis
  PVG::TextureSynthesis PVG::Core VTK::CommonCore VTK::CommonDataModel GTest::gtest GTest::gtest_main)
gtest_discover_tests(PVGDistortedSynthesisRealTests
  TEST_PREFIX "DistortedSynthesisReal."
  DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS unit TIMEOUT 300)

# Not a test: prints the quality table of Documentation/distorted-synthesis.md over every pattern.
add_executable(pvg-distorted-evaluation pvgDistortedEvaluation.cxx)
target_link_libraries(pvg-distorted-evaluation PRIVATE PVG::DistortedSynthesis
  PVG::TextureSynthesis PVG::Core VTK::CommonCore VTK::CommonDataModel)
