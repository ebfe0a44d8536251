# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# PVG::Interaction: interactor styles for strokes (and later the knife), stroke overlays.
set(classes
  vtkPVGInteractorStyleStroke
  vtkPVGStrokeRepresentation)

vtk_module_add_module(PVG::Interaction
  CLASSES ${classes})
