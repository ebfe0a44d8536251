# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# Draws a known scene through pvg::QVTKOpenGLWidget and checks the grabbed pixels, the
# resize, wheel, mouse and timer forwarding (label "image": it renders, under Xvfb).
add_executable(PVGGUISupportQt6Tests TestQVTKOpenGLWidget.cxx)
target_link_libraries(PVGGUISupportQt6Tests PRIVATE PVG::GUISupportQt6
  VTK::CommonCore VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingUI
  VTK::FiltersSources VTK::InteractionStyle Qt6::Widgets)
vtk_module_autoinit(TARGETS PVGGUISupportQt6Tests MODULES
  VTK::RenderingOpenGL2 VTK::InteractionStyle)
add_test(NAME GUISupportQt6.QVTKOpenGLWidget COMMAND PVGGUISupportQt6Tests)
set_tests_properties(GUISupportQt6.QVTKOpenGLWidget PROPERTIES
  LABELS image
  TIMEOUT 120
  ENVIRONMENT "QT_QPA_PLATFORM=xcb")
