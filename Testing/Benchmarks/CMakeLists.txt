# Benchmarks (Google Benchmark), not part of the test run. One command runs them all and
# writes JSON: Utilities/benchmark.sh (see Documentation/benchmarks.md).
find_package(benchmark REQUIRED)
add_executable(pvg-benchmarks
  pvgBenchmarkMain.cxx
  BenchmarkVolumeCatcher.cxx
  BenchmarkTopology.cxx
  BenchmarkSketch.cxx
  BenchmarkVolumeIO.cxx)
target_link_libraries(pvg-benchmarks PRIVATE PVG::Segmentation PVG::Rendering PVG::Core PVG::Topology PVG::Sketch
  PVGSegmentationTestSupport PVGSketchTestSupport VTK::ImagingCore VTK::IOImage benchmark::benchmark)
