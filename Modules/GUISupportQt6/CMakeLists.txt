# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# PVG::GUISupportQt6: hosts a VTK render window in a Qt6 QOpenGLWidget.
# Debian's VTK::GUISupportQt is built against Qt5 and must never be linked next to Qt6
# (Documentation/platform-notes.md, "Qt 6 next to VTK"), so PVG carries its own small adapter. Its classes are Qt
# classes, not vtkObjects: plain SOURCES/HEADERS, moc'ed by AUTOMOC, not wrapped.
set(sources
  pvgQVTKOpenGLWidget.cxx)
set(headers
  pvgQVTKOpenGLWidget.h)

vtk_module_add_module(PVG::GUISupportQt6
  SOURCES ${sources}
  HEADERS ${headers})
vtk_module_set_properties(PVG::GUISupportQt6 AUTOMOC ON)
vtk_module_link(PVG::GUISupportQt6 PUBLIC
  Qt6::Core Qt6::Gui Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets)
