# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# PVG::Topology tests (GoogleTest): enumerator counts and a brute-force cross-check, meshes of
# random stacks, formats and bad input ("unit"); the CGAL liver stack (skipped when absent).
add_executable(PVGTopologyUnitTests
  TestContourStack.cxx
  TestSaddleFolds.cxx
  TestStackMesher.cxx
  TestStackRanking.cxx
  TestTopologyEnumerator.cxx)
target_link_libraries(PVGTopologyUnitTests PRIVATE PVG::Topology PVG::Core
  VTK::CommonCore VTK::CommonDataModel GTest::gtest GTest::gtest_main)
gtest_discover_tests(PVGTopologyUnitTests
  TEST_PREFIX "Topology."
  DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS unit)

# The liver label map of libcgal-demo: PVG_CGAL_DEMO_DATA, else build/ExternalData/cgal-demo
# (Utilities/pvg-environment.sh: pvg_fetch_cgal_demo_data).
add_executable(PVGTopologyLiverTests TestLiverStack.cxx)
target_link_libraries(PVGTopologyLiverTests PRIVATE PVG::Topology PVG::Core
  VTK::CommonCore VTK::CommonDataModel GTest::gtest GTest::gtest_main)
target_compile_definitions(PVGTopologyLiverTests PRIVATE
  PVG_CGAL_DEMO_DEFAULT="${PROJECT_BINARY_DIR}/ExternalData/cgal-demo")
gtest_discover_tests(PVGTopologyLiverTests
  TEST_PREFIX "Topology."
  DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS unit TIMEOUT 300)

# The evaluation on whole organs (Documentation/contour-topology.md): not a test, a command.
add_executable(pvg-topology-evaluation pvgTopologyEvaluationMain.cxx pvgTopologyEvaluation.cxx)
target_link_libraries(pvg-topology-evaluation PRIVATE PVG::Topology PVG::Core
  VTK::CommonCore VTK::CommonDataModel)
target_compile_definitions(pvg-topology-evaluation PRIVATE
  PVG_CGAL_DEMO_DEFAULT="${PROJECT_BINARY_DIR}/ExternalData/cgal-demo")

# The acceptance on whole organs (issue 15): the evaluation's cases with the evidence ranking.
add_executable(PVGTopologyAcceptanceTests TestTopologyAcceptance.cxx pvgTopologyEvaluation.cxx)
target_link_libraries(PVGTopologyAcceptanceTests PRIVATE PVG::Topology PVG::Core
  VTK::CommonCore VTK::CommonDataModel GTest::gtest GTest::gtest_main)
target_compile_definitions(PVGTopologyAcceptanceTests PRIVATE
  PVG_CGAL_DEMO_DEFAULT="${PROJECT_BINARY_DIR}/ExternalData/cgal-demo")
gtest_discover_tests(PVGTopologyAcceptanceTests
  TEST_PREFIX "Topology."
  DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS unit TIMEOUT 400)
