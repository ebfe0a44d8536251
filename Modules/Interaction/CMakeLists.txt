# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# PVG::Interaction: interactor styles for strokes and for the knife (its gestures recorded as
# knife scripts of PVG::Knife, which this module depends on), stroke overlays.
set(classes
  vtkPVGInteractorStyleKnife
  vtkPVGInteractorStyleStroke
  vtkPVGStrokeRepresentation)

vtk_module_add_module(PVG::Interaction
  CLASSES ${classes})
