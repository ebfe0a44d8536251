# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# The `pvg` command-line tool: one pvg<Name>Command.cxx per subcommand.
add_executable(pvg
  pvg.cxx
  pvgCommandLine.cxx
  pvgRenderCommand.cxx
  pvgInfoCommand.cxx
  pvgLocateCommand.cxx
  pvgCatchCommand.cxx
  pvgTopologyCommand.cxx
  pvgSketchCommand.cxx
  pvgCutCommand.cxx
  pvgKnifeCommand.cxx
  pvgSynthesizeCommand.cxx
  pvgStitchCommand.cxx
  pvgISIOutputs.cxx
  pvgIllustrateCommand.cxx
  pvgIllustrateOutputs.cxx
  pvgOffscreenPicture.cxx
  pvgProgressBar.cxx)
target_link_libraries(pvg PRIVATE PVG::Core PVG::Rendering PVG::Segmentation PVG::Topology PVG::Sketch
  PVG::Cutting PVG::Knife PVG::TextureSynthesis PVG::DistortedSynthesis PVG::Illustration VTK::FiltersCore
  VTK::CommonCore VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2
  VTK::IOImage VTK::IOXML VTK::InteractionStyle VTK::RenderingFreeType nlohmann_json::nlohmann_json)
target_include_directories(pvg PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
vtk_module_autoinit(TARGETS pvg MODULES
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
