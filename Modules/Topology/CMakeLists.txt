# PVG::Topology: Owada's contour topology enumerator (dissertation, chapter 5).
set(classes
  vtkPVGContourStackMesher
  vtkPVGContourStackReader
  vtkPVGContourTopology)

# Plain C++ cores (namespace pvg), tested directly with GoogleTest; not wrapped.
set(sources
  pvgContourGeometry.cxx
  pvgContourStack.cxx
  pvgContourTiling.cxx
  pvgContourTree.cxx
  pvgINRReader.cxx
  pvgLabelContours.cxx
  pvgStackMesher.cxx
  pvgStackTopology.cxx
  pvgTopologyEnumerator.cxx)
set(headers
  pvgContourGeometry.h
  pvgContourStack.h
  pvgContourTiling.h
  pvgContourTree.h
  pvgINRReader.h
  pvgLabelContours.h
  pvgStackMesher.h
  pvgStackTopology.h
  pvgTopologyEnumerator.h)

vtk_module_add_module(PVG::Topology
  CLASSES ${classes}
  SOURCES ${sources}
  NOWRAP_HEADERS ${headers})
# .inr.gz (CGAL's demo images) are gzip-compressed.
find_package(ZLIB REQUIRED)
vtk_module_link(PVG::Topology PRIVATE ZLIB::ZLIB nlohmann_json::nlohmann_json)
