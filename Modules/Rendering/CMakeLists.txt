# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# PVG::Rendering: transfer-function presets (ParaView preset JSON) and volume views.
set(classes
  vtkPVGTransferFunctionPreset
  vtkPVGVolumeScene)

set(sources
  pvgAnatomicalView.cxx
  pvgTransferFunctionPresetFile.cxx)
set(headers
  pvgAnatomicalView.h
  pvgTransferFunctionPresetFile.h)

vtk_module_add_module(PVG::Rendering
  CLASSES ${classes}
  SOURCES ${sources}
  NOWRAP_HEADERS ${headers})
vtk_module_link(PVG::Rendering PRIVATE nlohmann_json::nlohmann_json)
# Executables that render call vtk_module_autoinit for VTK::RenderingOpenGL2 and
# VTK::RenderingVolumeOpenGL2, so that vtkSmartVolumeMapper finds its OpenGL implementation.
