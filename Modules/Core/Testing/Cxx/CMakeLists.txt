# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# Unit tests of PVG::Core's plain C++ cores and filters (GoogleTest, label "unit").
add_executable(PVGCoreUnitTests
  TestAtomicFile.cxx
  TestCamera.cxx
  TestJsonFormats.cxx
  TestJsonLimits.cxx
  TestStrokeGeometry.cxx
  TestStrokeSweep.cxx
  TestVolumeIO.cxx
  TestVolumeIOLimits.cxx
  TestMeshIO.cxx
  TestMeshIOLimits.cxx
  TestMeshIOReaderAgreement.cxx
  TestOutputTransaction.cxx
  TestFilterError.cxx
  TestFuzzCorpus.cxx
  TestXmlDataChecks.cxx
  TestPatientSpace.cxx)
target_link_libraries(PVGCoreUnitTests PRIVATE PVG::Core
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersSources VTK::ImagingCore VTK::RenderingCore VTK::RenderingOpenGL2
  VTK::FiltersGeneral VTK::IOGeometry VTK::IOXML GTest::gtest GTest::gtest_main ${ITK_LIBRARIES})
# TestPatientSpace reads masks with ITK itself: ITK's index-to-physical mapping is the reference.
target_include_directories(PVGCoreUnitTests PRIVATE ${ITK_INCLUDE_DIRS})
# TestFuzzCorpus reads the readers' fuzz corpora in place.
target_compile_definitions(PVGCoreUnitTests PRIVATE
  PVG_FUZZ_CORPUS_DIR="${PROJECT_SOURCE_DIR}/Testing/Fuzz/corpus")
vtk_module_autoinit(TARGETS PVGCoreUnitTests MODULES VTK::RenderingOpenGL2)
gtest_discover_tests(PVGCoreUnitTests
  TEST_PREFIX "Core."
  DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS unit ENVIRONMENT "PVG_TEST_TMP=${PROJECT_BINARY_DIR}/Testing/Temporary")
