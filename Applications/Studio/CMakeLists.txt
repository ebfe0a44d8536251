# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# pvg-studio: the Qt6 desktop shell. VTK is hosted by PVG::GUISupportQt6 (never Debian's
# Qt5-based VTK::GUISupportQt: PLATFORM.md, "Qt6 and VTK").
#
# The kit (window, options, registry, shared helpers) and the workflows are one object
# library, linked by pvg-studio and by the test build pvg-studio-test (which adds a test-only
# workflow). Each workflow registers itself (pvgStudioRegistry.h): adding one means adding its
# files to PVG_STUDIO_WORKFLOWS and nothing else.
set(PVG_STUDIO_KIT
  pvgFilterRun.cxx
  pvgFilterRun.h
  pvgStrokeInput.cxx
  pvgStrokeInput.h
  pvgStrokeOverlay.cxx
  pvgStrokeOverlay.h
  pvgStudioDocument.cxx
  pvgStudioDocument.h
  pvgStudioKit.cxx
  pvgStudioKit.h
  pvgStudioMainWindow.cxx
  pvgStudioMainWindow.h
  pvgStudioMainWindowMenus.cxx
  pvgStudioMeasure.cxx
  pvgStudioMeasure.h
  pvgStudioOptions.cxx
  pvgStudioOptions.h
  pvgStudioRegistry.cxx
  pvgStudioRegistry.h
  pvgStudioScene.cxx
  pvgStudioScene.h
  pvgStudioScreenshot.cxx
  pvgStudioScreenshot.h
  pvgStudioSession.cxx
  pvgStudioSession.h
  pvgStudioWorkflow.h
  pvgVolumeFrameCache.cxx
  pvgVolumeFrameCache.h
  pvgWorkflowPanel.cxx
  pvgWorkflowPanel.h)
set(PVG_STUDIO_WORKFLOWS
  pvgInspectWorkflow.cxx
  pvgCatcherCoverage.cxx
  pvgCatcherCoverage.h
  pvgCatcherPanel.cxx
  pvgCatcherPanel.h
  pvgCatcherWorkflow.cxx
  pvgCatcherWorkflow.h
  pvgCatcherWorkflowFiles.cxx
  pvgTopologyPanel.cxx
  pvgTopologyPanel.h
  pvgTopologyState.cxx
  pvgTopologyState.h
  pvgTopologyView.cxx
  pvgTopologyView.h
  pvgTopologyContours.cxx
  pvgTopologyWorkflow.cxx
  pvgTopologyWorkflow.h
  pvgCameraTurn.cxx
  pvgCameraTurn.h
  pvgSketchPanel.cxx
  pvgSketchPanel.h
  pvgSketchWorkflow.cxx
  pvgSketchWorkflow.h
  pvgSketchWorkflowStrokes.cxx
  pvgIllustrationPanel.cxx
  pvgIllustrationPanel.h
  pvgIllustrationWorkflow.cxx
  pvgIllustrationWorkflow.h
  pvgIllustrationWorkflowCut.cxx
  pvgIllustrationWorkflowInput.cxx
  pvgIllustrationWorkflowModel.cxx
  pvgIllustrationWorkflowPanel.cxx)
# The Knife workflow: an object library of its own (it alone needs PVG::Knife), linked into
# pvg-studio and pvg-studio-test beside the others.
set(PVG_STUDIO_KNIFE
  pvgKnifeGame.cxx
  pvgKnifeGame.h
  pvgKnifePanel.cxx
  pvgKnifePanel.h
  pvgKnifeWorkflow.cxx
  pvgKnifeWorkflow.h
  pvgKnifeWorkflowFiles.cxx
  pvgKnifeWorkflowGame.cxx
  pvgKnifeWorkflowHistory.cxx
  pvgKnifeWorkflowStroke.cxx
  pvgKnifeWorkflowView.cxx)

set(pvg_studio_vtk_modules
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)

add_library(pvg-studio-objects OBJECT ${PVG_STUDIO_KIT} ${PVG_STUDIO_WORKFLOWS})
set_target_properties(pvg-studio-objects PROPERTIES AUTOMOC ON)
target_include_directories(pvg-studio-objects PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(pvg-studio-objects PUBLIC
  PVG::GUISupportQt6 PVG::Interaction PVG::Illustration PVG::Cutting PVG::Sketch PVG::Topology PVG::Segmentation PVG::Rendering PVG::Core
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersSources VTK::RenderingCore VTK::RenderingOpenGL2
  VTK::RenderingVolume VTK::RenderingVolumeOpenGL2 VTK::RenderingUI VTK::InteractionStyle
  VTK::RenderingFreeType
  Qt6::Core Qt6::Gui Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets)
vtk_module_autoinit(TARGETS pvg-studio-objects MODULES ${pvg_studio_vtk_modules})

add_library(pvg-studio-knife OBJECT ${PVG_STUDIO_KNIFE})
target_link_libraries(pvg-studio-knife PUBLIC pvg-studio-objects PVG::Interaction PVG::Knife
  PVG::Cutting)
vtk_module_autoinit(TARGETS pvg-studio-knife MODULES ${pvg_studio_vtk_modules})

add_executable(pvg-studio pvgStudioMain.cxx)
target_link_libraries(pvg-studio PRIVATE pvg-studio-objects pvg-studio-knife)
vtk_module_autoinit(TARGETS pvg-studio MODULES ${pvg_studio_vtk_modules})

if(PVG_BUILD_TESTING)
  # The studio with one more workflow from a test-only source (Testing/E2E/test_studio_registry.py).
  add_executable(pvg-studio-test pvgStudioMain.cxx Testing/pvgStudioTestWorkflow.cxx)
  target_link_libraries(pvg-studio-test PRIVATE pvg-studio-objects pvg-studio-knife)
  vtk_module_autoinit(TARGETS pvg-studio-test MODULES ${pvg_studio_vtk_modules})
endif()

if(PVG_BUILD_TESTING)
  # The kit's own tests (registry, options, FilterRun, document, stale state), under Xvfb.
  add_executable(PVGStudioKitTests Testing/TestStudioKit.cxx)
  target_link_libraries(PVGStudioKitTests PRIVATE pvg-studio-objects GTest::gtest)
  vtk_module_autoinit(TARGETS PVGStudioKitTests MODULES ${pvg_studio_vtk_modules})
  add_test(NAME Studio.Kit COMMAND PVGStudioKitTests)
  set_tests_properties(Studio.Kit PROPERTIES LABELS "unit;image" TIMEOUT 180
    ENVIRONMENT "QT_QPA_PLATFORM=xcb")
endif()

if(PVG_BUILD_TESTING)
  # The Illustration workflow in a real window (Testing/TestStudioIllustration.cxx), under Xvfb.
  add_executable(PVGStudioIllustrationTests Testing/TestStudioIllustration.cxx)
  target_link_libraries(PVGStudioIllustrationTests PRIVATE pvg-studio-objects GTest::gtest)
  vtk_module_autoinit(TARGETS PVGStudioIllustrationTests MODULES ${pvg_studio_vtk_modules})
  add_test(NAME Studio.Illustration COMMAND PVGStudioIllustrationTests)
  set_tests_properties(Studio.Illustration PROPERTIES LABELS "unit;image" TIMEOUT 300
    ENVIRONMENT "QT_QPA_PLATFORM=xcb")
  # The Knife workflow's undo and redo through Qt key events, its freeform stroke cut through
  # Qt mouse events (Testing/TestStudioKnife.cxx), under Xvfb.
  find_package(Qt6 6.2 REQUIRED COMPONENTS Test)
  add_executable(PVGStudioKnifeTests Testing/TestStudioKnife.cxx)
  target_link_libraries(PVGStudioKnifeTests PRIVATE pvg-studio-objects pvg-studio-knife
    Qt6::Test GTest::gtest)
  vtk_module_autoinit(TARGETS PVGStudioKnifeTests MODULES ${pvg_studio_vtk_modules})
  add_test(NAME Studio.Knife COMMAND PVGStudioKnifeTests)
  set_tests_properties(Studio.Knife PROPERTIES LABELS "unit;image" TIMEOUT 300
    ENVIRONMENT "QT_QPA_PLATFORM=xcb")
  # The Knife workflow end to end (Testing/test_studio_knife.py): scripts sent as mouse events,
  # recorded, and replayed by pvg knife to the same pieces. Under Xvfb (xvfb-run ctest).
  add_test(NAME e2e.studio.knife
    COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/Testing/test_studio_knife.py")
  set_tests_properties(e2e.studio.knife PROPERTIES LABELS e2e TIMEOUT 300
    ENVIRONMENT "PVG_BIN=$<TARGET_FILE:pvg>;PVG_STUDIO_BIN=$<TARGET_FILE:pvg-studio>;PVG_SOURCE_DIR=${PROJECT_SOURCE_DIR};PVG_TEST_TMP=${PROJECT_BINARY_DIR}/Testing/Temporary;QT_QPA_PLATFORM=xcb")
endif()
