# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# PVG::DistortedSynthesis: patch-based distorted texture synthesis on irregularly sampled images
# (dissertation, appendix A). CGAL is included only by pvgAlphaShape.cxx, Boost.Graph only by
# pvgGraphCutBoost.cxx (the reference cut).
set(classes
  vtkPVGImageToISI
  vtkPVGDistortedSynthesis
  vtkPVGISISeam)

# Plain C++ cores (namespace pvg), tested directly with GoogleTest; not wrapped.
set(sources
  pvgAlphaShape.cxx
  pvgDistortedSynthesis.cxx
  pvgDistortionMeasure.cxx
  pvgDistortionField.cxx
  pvgGraphCut.cxx
  pvgGraphCutBoost.cxx
  pvgISI.cxx
  pvgISISeam.cxx
  pvgISIVTK.cxx
  pvgPatchDistortion.cxx
  pvgPlanarCut.cxx)
set(headers
  pvgAlphaShape.h
  pvgDistortedSynthesis.h
  pvgDistortionMeasure.h
  pvgDistortionField.h
  pvgGraphCut.h
  pvgGraphCutInput.h
  pvgISI.h
  pvgISISeam.h
  pvgISIVTK.h
  pvgPatchDistortion.h)

vtk_module_add_module(PVG::DistortedSynthesis
  CLASSES ${classes}
  SOURCES ${sources}
  NOWRAP_HEADERS ${headers})
vtk_module_link(PVG::DistortedSynthesis PRIVATE CGAL::CGAL)
