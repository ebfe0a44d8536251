# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# PVG::Segmentation: the volume catcher (dissertation, chapter 6).
set(classes
  vtkPVGSilhouetteCoefficient
  vtkPVGStatisticalRegionMerging
  vtkPVGStrokeConstraints
  vtkPVGStrokeDepth
  vtkPVGVolumeCatcher)

# Plain C++ cores (namespace pvg), tested directly with GoogleTest; not wrapped.
set(sources
  pvgBoundaryPeel.cxx
  pvgCatcherImages.cxx
  pvgDepthPath.cxx
  pvgLabelSurface.cxx
  pvgLatticeGrid.cxx
  pvgMaskMorphology.cxx
  pvgRegionMerging.cxx
  pvgRegionMergingGraph.cxx
  pvgSilhouette.cxx
  pvgStrokeConstraints.cxx
  pvgVolumeCatcher.cxx)
set(headers
  pvgCatcherImages.h
  pvgDepthPath.h
  pvgLabelSurface.h
  pvgLargeBuffer.h
  pvgLatticeGrid.h
  pvgMaskMorphology.h
  pvgRegionMerging.h
  pvgSilhouette.h
  pvgStrokeConstraints.h
  pvgVolumeCatcher.h)

vtk_module_add_module(PVG::Segmentation
  CLASSES ${classes}
  SOURCES ${sources}
  NOWRAP_HEADERS ${headers})
