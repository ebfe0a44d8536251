# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# PVG::Illustration: volumetric illustration (dissertation, chapter 4): the model file, thin-plate
# guidance fields (Eigen), the section of a cut and its per-region synthesis, the reference cube.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

set(classes
  vtkPVGIllustrationSection)

# Plain C++ cores (namespace pvg), tested directly with GoogleTest; not wrapped.
set(sources
  pvgIllustrationModel.cxx
  pvgIllustrationModelWriter.cxx
  pvgIllustrationPatch.cxx
  pvgIllustrationScript.cxx
  pvgIllustrationQuality.cxx
  pvgIllustrationSection.cxx
  pvgIllustrationTexture.cxx
  pvgLayeredGuidance.cxx
  pvgOrientedGuidance.cxx
  pvgPointInMesh.cxx
  pvgReferenceCube.cxx
  pvgSectionGrid.cxx
  pvgSectionImage.cxx
  pvgThinPlate.cxx)
set(headers
  pvgIllustrationModel.h
  pvgIllustrationModelWriter.h
  pvgIllustrationPatch.h
  pvgIllustrationScript.h
  pvgIllustrationQuality.h
  pvgIllustrationSection.h
  pvgLayeredGuidance.h
  pvgOrientedGuidance.h
  pvgPointInMesh.h
  pvgReferenceCube.h
  pvgSectionGrid.h
  pvgSectionImage.h
  pvgThinPlate.h)

# Shared by the model file's two readers only; not installed.
set(private_headers
  pvgIllustrationModelParsing.h)

vtk_module_add_module(PVG::Illustration
  CLASSES ${classes}
  SOURCES ${sources}
  NOWRAP_HEADERS ${headers}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(PVG::Illustration PRIVATE Eigen3::Eigen)
