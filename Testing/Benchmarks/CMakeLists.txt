# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# Benchmarks (Google Benchmark), not part of the test run. One command runs them all and
# writes JSON: Utilities/benchmark.sh (see Documentation/benchmarks.md).
find_package(benchmark REQUIRED)
add_executable(pvg-benchmarks
  pvgBenchmarkMain.cxx
  BenchmarkVolumeCatcher.cxx
  BenchmarkTopology.cxx
  BenchmarkSketch.cxx
  BenchmarkTextureSynthesis.cxx
  BenchmarkDistortedSynthesis.cxx
  BenchmarkCutting.cxx
  BenchmarkIllustration.cxx
  BenchmarkKnife.cxx
  BenchmarkVolumeIO.cxx)
target_link_libraries(pvg-benchmarks PRIVATE PVG::Segmentation PVG::Rendering PVG::Core PVG::Topology PVG::Sketch
  PVG::TextureSynthesis PVG::DistortedSynthesis PVG::Cutting PVG::Illustration PVG::Knife
  PVGSegmentationTestSupport PVGSketchTestSupport PVGCuttingTestSupport VTK::ImagingCore VTK::ImagingGeneral
  VTK::IOImage VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersModeling VTK::IOPLY benchmark::benchmark)
