# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# PVG::Knife: the knife of the dissertation's chapter 7 (cut, peel and deform a closed model by
# recorded mouse gestures), on top of PVG::Cutting's exact cuts. No CGAL include here: every
# cut goes through pvg::CutSolids.
# The knife's interactor style is in PVG::Interaction (which depends on this module).
set(classes
  vtkPVGKnifeCut
  vtkPVGKnifeCapColors)

# Plain C++ cores (namespace pvg), tested directly with GoogleTest; not wrapped.
set(sources
  pvgKnifeScript.cxx
  pvgKnifeFrame.cxx
  pvgKnifeDepthImage.cxx
  pvgKnifePath.cxx
  pvgKnifeDeformation.cxx
  pvgKnifePreview.cxx
  pvgKnifeSession.cxx
  pvgKnifeGestures.cxx
  pvgKnifePieces.cxx
  pvgKnifeCapTexture.cxx
  pvgKnifeVolumeColours.cxx
  pvgKnifeIllustration.cxx
  pvgKnifeTarget.cxx)
set(headers
  pvgKnifeScript.h
  pvgKnifeFrame.h
  pvgKnifeDepthImage.h
  pvgKnifePath.h
  pvgKnifeDeformation.h
  pvgKnifePreview.h
  pvgKnifeSession.h
  pvgKnifeGestures.h
  pvgKnifePieces.h
  pvgKnifeCapTexture.h
  pvgKnifeVolumeColours.h
  pvgKnifeIllustration.h
  pvgKnifeTarget.h)

vtk_module_add_module(PVG::Knife
  CLASSES ${classes}
  SOURCES ${sources}
  NOWRAP_HEADERS ${headers})
