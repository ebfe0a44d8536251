# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# PVG::Cutting: closed meshes split by cutting surfaces (dissertation, chapters 4 and 7).
# CGAL (header-only, slow to compile) is included only by pvgSolidMesh.cxx, pvgMeshCut.cxx,
# pvgMeshBand.cxx, pvgSolidRelations.cxx and pvgSolidOverlap.cxx (through the private pvgCGALTypes.h).
set(classes
  vtkPVGMeshCut
  vtkPVGPieceSelection
  vtkPVGCloseHoles)

# Plain C++ cores (namespace pvg), tested directly with GoogleTest; not wrapped.
set(sources
  pvgMeshBand.cxx
  pvgMeshCut.cxx
  pvgPolyDataMesh.cxx
  pvgSolidMesh.cxx
  pvgSolidRelations.cxx
  pvgSolidOverlap.cxx
  pvgStrokeCutSurface.cxx)
set(headers
  pvgMeshCut.h
  pvgPolyDataMesh.h
  pvgSolidMesh.h
  pvgSolidRelations.h
  pvgSolidOverlap.h
  pvgStrokeCutSurface.h)
# Shared by the CGAL .cxx files only; not installed.
set(private_headers
  pvgCGALTypes.h
  pvgMeshBand.h
  pvgMeshCutVisitor.h)

vtk_module_add_module(PVG::Cutting
  CLASSES ${classes}
  SOURCES ${sources}
  NOWRAP_HEADERS ${headers}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(PVG::Cutting PRIVATE CGAL::CGAL)
