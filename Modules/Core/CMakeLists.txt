# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# PVG::Core: strokes and cameras, the sweep surface of a stroke, JSON formats, volume and mesh IO.
set(classes
  vtkPVGStroke
  vtkPVGStrokeSweep
  vtkPVGVolumeReader
  vtkPVGVolumeWriter
  vtkPVGMeshReader
  vtkPVGMeshWriter)

# Plain C++ cores (namespace pvg), tested directly with GoogleTest; not wrapped.
set(sources
  pvgCamera.cxx
  pvgError.cxx
  pvgFilterError.cxx
  pvgJsonFormats.cxx
  pvgJsonValue.cxx
  pvgStrokeGeometry.cxx
  pvgSweepLattice.cxx
  pvgDataLocator.cxx
  pvgAtomicFile.cxx
  pvgVolumeIO.cxx
  pvgVolumeIOChecks.cxx
  pvgVolumeIOITK.cxx
  pvgVolumeIOSLC.cxx
  pvgVolumeIOVTK.cxx
  pvgMeshIO.cxx
  pvgMeshIOChecks.cxx
  pvgMeshIOStl.cxx
  pvgPatientSpace.cxx
  pvgVTKErrorCatcher.cxx
  pvgXmlDataChecks.cxx)
set(headers
  pvgCamera.h
  pvgError.h
  pvgFilterError.h
  pvgJsonFormats.h
  pvgJsonValue.h
  pvgStrokeGeometry.h
  pvgSweepLattice.h
  pvgDataLocator.h
  pvgAtomicFile.h
  pvgVolumeIO.h
  pvgMeshIO.h
  pvgPatientSpace.h
  ${CMAKE_CURRENT_BINARY_DIR}/pvgConfigure.h)

configure_file(pvgConfigure.h.in pvgConfigure.h @ONLY)

vtk_module_add_module(PVG::Core
  CLASSES ${classes}
  SOURCES ${sources}
  NOWRAP_HEADERS ${headers})

# JSON and ITK stay private: ITK's image IO is included by pvgVolumeIOITK.cxx alone.
find_package(ZLIB REQUIRED)
vtk_module_link(PVG::Core PRIVATE nlohmann_json::nlohmann_json ZLIB::ZLIB ${ITK_LIBRARIES})
vtk_module_include(PVG::Core PRIVATE ${ITK_INCLUDE_DIRS})
