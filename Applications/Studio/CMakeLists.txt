# pvg-studio: the Qt6 desktop shell. VTK is hosted by PVG::GUISupportQt6 (never Debian's
# Qt5-based VTK::GUISupportQt: PLATFORM.md, "Qt6 and VTK").
add_executable(pvg-studio
  pvgCameraTurn.cxx
  pvgCameraTurn.h
  pvgCatcherWorkflow.cxx
  pvgCatcherWorkflow.h
  pvgStudioMain.cxx
  pvgStudioMainWindow.cxx
  pvgStudioMainWindow.h
  pvgStudioOptions.cxx
  pvgStudioOptions.h
  pvgStudioScene.cxx
  pvgStudioScene.h
  pvgSketchWorkflow.cxx
  pvgSketchWorkflow.h
  pvgStudioWorkflow.h
  pvgWorkflowPanel.cxx
  pvgWorkflowPanel.h
  pvgTopologyWorkflow.cxx
  pvgTopologyWorkflow.h)
set_target_properties(pvg-studio PROPERTIES AUTOMOC ON)
target_include_directories(pvg-studio PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(pvg-studio PRIVATE
  PVG::GUISupportQt6 PVG::Interaction PVG::Sketch PVG::Topology PVG::Segmentation PVG::Rendering PVG::Core
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersSources VTK::RenderingCore VTK::RenderingOpenGL2
  VTK::RenderingVolume VTK::RenderingVolumeOpenGL2 VTK::RenderingUI VTK::InteractionStyle
  VTK::RenderingFreeType
  Qt6::Core Qt6::Gui Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets)
vtk_module_autoinit(TARGETS pvg-studio MODULES
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
