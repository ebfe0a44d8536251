# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# PVG::TextureSynthesis: 2D pixel-based synthesis (dissertation, chapter 4: the sections of
# volumetric illustrations; Wei & Levoy 2000, Tong et al. 2002), quality measures, GIMP patterns.
set(classes
  vtkPVGGimpPatternReader
  vtkPVGTextureSynthesis)

# Plain C++ cores (namespace pvg), tested directly with GoogleTest; not wrapped.
set(sources
  pvgFeatureTree.cxx
  pvgGimpPattern.cxx
  pvgSynthesisImage.cxx
  pvgSynthesisQuality.cxx
  pvgStructureTensor.cxx
  pvgSynthesisVTK.cxx
  pvgTextureExemplar.cxx
  pvgTextureSynthesis.cxx)
set(headers
  pvgFeatureTree.h
  pvgGimpPattern.h
  pvgSynthesisImage.h
  pvgSynthesisQuality.h
  pvgStructureTensor.h
  pvgSynthesisVTK.h
  pvgTextureExemplar.h
  pvgTextureSynthesis.h)

vtk_module_add_module(PVG::TextureSynthesis
  CLASSES ${classes}
  SOURCES ${sources}
  NOWRAP_HEADERS ${headers})
