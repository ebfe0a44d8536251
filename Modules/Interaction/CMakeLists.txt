# PVG::Interaction: interactor styles for strokes (and later the knife), stroke overlays.
set(classes
  vtkPVGInteractorStyleStroke
  vtkPVGStrokeRepresentation)

vtk_module_add_module(PVG::Interaction
  CLASSES ${classes})
