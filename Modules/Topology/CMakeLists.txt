# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# PVG::Topology: Owada's contour topology enumerator (dissertation, chapter 5).
set(classes
  vtkPVGContourStackMesher
  vtkPVGContourStackReader
  vtkPVGContourTopology)

# Plain C++ cores (namespace pvg), tested directly with GoogleTest; not wrapped.
set(sources
  pvgContourGeometry.cxx
  pvgContourOverlap.cxx
  pvgContourStack.cxx
  pvgContourTiling.cxx
  pvgContourTree.cxx
  pvgINRReader.cxx
  pvgLabelContours.cxx
  pvgMeshFolds.cxx
  pvgMeshSubdivision.cxx
  pvgMeshSelfIntersection.cxx
  pvgStackMesher.cxx
  pvgStackRanking.cxx
  pvgStackSurface.cxx
  pvgStackTopology.cxx
  pvgTopologyEnumerator.cxx)
set(headers
  pvgContourGeometry.h
  pvgContourOverlap.h
  pvgContourStack.h
  pvgContourTiling.h
  pvgContourTree.h
  pvgINRReader.h
  pvgLabelContours.h
  pvgMeshFolds.h
  pvgMeshSubdivision.h
  pvgMeshSelfIntersection.h
  pvgStackMesher.h
  pvgStackRanking.h
  pvgStackSurface.h
  pvgStackTopology.h
  pvgTopologyEnumerator.h)

vtk_module_add_module(PVG::Topology
  CLASSES ${classes}
  SOURCES ${sources}
  NOWRAP_HEADERS ${headers})
# .inr.gz (CGAL's demo images) are gzip-compressed.
find_package(ZLIB REQUIRED)
vtk_module_link(PVG::Topology PRIVATE ZLIB::ZLIB nlohmann_json::nlohmann_json)
# CGAL (header-only; pvgMeshSelfIntersection.cxx is the only file that includes it) checks
# the meshes for self-intersection. Found here, not in the top-level CMakeLists.
find_package(CGAL REQUIRED)
vtk_module_link(PVG::Topology PRIVATE CGAL::CGAL)
