# PVG::Sketch: unit tests (GoogleTest, label "unit").
add_library(PVGSketchTestSupport STATIC pvgSketchStrokes.cxx)
target_link_libraries(PVGSketchTestSupport PUBLIC PVG::Sketch PVG::Core)
target_include_directories(PVGSketchTestSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")

add_executable(PVGSketchUnitTests
  TestSketchGrid.cxx
  TestSketchOperations.cxx
  TestSketchScript.cxx)
target_link_libraries(PVGSketchUnitTests PRIVATE PVG::Sketch PVG::Core PVGSketchTestSupport
  VTK::CommonDataModel GTest::gtest GTest::gtest_main)
target_compile_definitions(PVGSketchUnitTests PRIVATE "PVG_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
gtest_discover_tests(PVGSketchUnitTests
  TEST_PREFIX "Sketch."
  DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS unit TIMEOUT 300)

# Not a test: writes the example scripts of Data/Sketch (they were made with it).
add_executable(pvg-sketch-scripts pvgSketchScriptsTool.cxx)
target_link_libraries(pvg-sketch-scripts PRIVATE PVGSketchTestSupport)
