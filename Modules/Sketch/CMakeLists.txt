# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# PVG::Sketch: the volumetric sketch modeler (dissertation, chapter 3).
set(classes
  vtkPVGSketchCreate
  vtkPVGSketchCut
  vtkPVGSketchExtrude
  vtkPVGSketchModel
  vtkPVGSketchNPRScene
  vtkPVGSketchOperation
  vtkPVGSketchPendingStrokes
  vtkPVGSketchSweep)

# Plain C++ cores (namespace pvg), tested directly with GoogleTest; not wrapped.
set(sources
  pvgFeatureLines.cxx
  pvgMeshTopology.cxx
  pvgSketchCreate.cxx
  pvgSketchCut.cxx
  pvgSketchExtrude.cxx
  pvgSketchGrid.cxx
  pvgSketchMarch.cxx
  pvgSketchModel.cxx
  pvgSketchProjection.cxx
  pvgSketchRaster.cxx
  pvgSketchScript.cxx
  pvgSketchSurface.cxx
  pvgSketchSweep.cxx)
set(headers
  pvgFeatureLines.h
  pvgMeshTopology.h
  pvgSketchCreate.h
  pvgSketchCut.h
  pvgSketchExtrude.h
  pvgSketchGrid.h
  pvgSketchMarch.h
  pvgSketchModel.h
  pvgSketchProjection.h
  pvgSketchRaster.h
  pvgSketchScript.h
  pvgSketchSurface.h
  pvgSketchSweep.h)

vtk_module_add_module(PVG::Sketch
  CLASSES ${classes}
  SOURCES ${sources}
  NOWRAP_HEADERS ${headers})

# JSON stays private: only pvgSketchScript.cxx includes it.
vtk_module_link(PVG::Sketch PRIVATE nlohmann_json::nlohmann_json)
