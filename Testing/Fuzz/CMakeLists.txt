# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# PVG's libFuzzer targets: a project of its own, built with clang into its own folder by
# Utilities/fuzz.sh (not part of the main build). The readers and parsers under test are
# compiled here with coverage instrumentation and ASan + UBSan; what they call beyond that
# (sketch and topology internals) links from a main build's shared libraries.
cmake_minimum_required(VERSION 3.16)
project(PVGFuzz C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

set(PVG_MAIN_BUILD_DIR "" CACHE PATH "A configured and built main PVG build (for its module headers and libraries)")
if(NOT EXISTS "${PVG_MAIN_BUILD_DIR}/Modules/Core/PVGCoreModule.h")
  message(FATAL_ERROR "PVG_MAIN_BUILD_DIR must name a built PVG build folder")
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "libFuzzer targets need clang (CXX=clang++)")
endif()

find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMisc FiltersCore FiltersGeneral
  IOCore IOGeometry IOImage IOLegacy IOPLY IOXML RenderingCore)
find_package(ITK 5.2 REQUIRED COMPONENTS ITKCommon ITKIOImageBase ITKIONIFTI ITKIONRRD ITKIOMeta ITKIOGDCM)
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)

set(src "${CMAKE_CURRENT_SOURCE_DIR}/../../Modules")
set(sanitize -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)

# Everything a reader or parser runs, instrumented for coverage. pvgVolumeIOITK.cxx is the
# exception: Debian's ITK 5.2 ships compiler information for GCC only (itk_compiler_detection.h
# stops with "Unsupported compiler" under clang), so the ITK calls come from the main build's
# libPVGCore, uninstrumented; the header checks they make first are instrumented here.
add_library(pvgfuzzed STATIC
  ${src}/Core/pvgAtomicFile.cxx ${src}/Core/pvgCamera.cxx ${src}/Core/pvgDataLocator.cxx
  ${src}/Core/pvgError.cxx ${src}/Core/pvgJsonFormats.cxx ${src}/Core/pvgJsonValue.cxx
  ${src}/Core/pvgMeshIO.cxx ${src}/Core/pvgMeshIOChecks.cxx ${src}/Core/pvgMeshIOStl.cxx
  ${src}/Core/pvgStrokeGeometry.cxx
  ${src}/Core/pvgVTKErrorCatcher.cxx ${src}/Core/pvgVolumeIO.cxx ${src}/Core/pvgVolumeIOChecks.cxx
  ${src}/Core/pvgVolumeIOSLC.cxx ${src}/Core/pvgVolumeIOVTK.cxx
  ${src}/Topology/pvgContourStack.cxx ${src}/Sketch/pvgSketchScript.cxx
  ${src}/Core/pvgXmlDataChecks.cxx
  ${src}/Rendering/pvgTransferFunctionPresetFile.cxx
  ${src}/Knife/pvgKnifeScript.cxx
  ${src}/Illustration/pvgIllustrationModel.cxx ${src}/Illustration/pvgIllustrationTexture.cxx)
target_include_directories(pvgfuzzed PUBLIC
  ${src}/Core ${src}/Topology ${src}/Sketch ${src}/Rendering ${src}/Knife ${src}/Illustration
  ${src}/Cutting ${src}/TextureSynthesis ${ITK_INCLUDE_DIRS}
  "${PVG_MAIN_BUILD_DIR}/Modules/Core" "${PVG_MAIN_BUILD_DIR}/Modules/Topology"
  "${PVG_MAIN_BUILD_DIR}/Modules/Sketch" "${PVG_MAIN_BUILD_DIR}/Modules/Rendering"
  "${PVG_MAIN_BUILD_DIR}/Modules/Knife" "${PVG_MAIN_BUILD_DIR}/Modules/Illustration"
  "${PVG_MAIN_BUILD_DIR}/Modules/Cutting" "${PVG_MAIN_BUILD_DIR}/Modules/TextureSynthesis")
target_compile_options(pvgfuzzed PUBLIC ${sanitize} -fsanitize=fuzzer-no-link)
target_link_libraries(pvgfuzzed PUBLIC ${VTK_LIBRARIES} ${ITK_LIBRARIES} nlohmann_json::nlohmann_json ZLIB::ZLIB
  "${PVG_MAIN_BUILD_DIR}/lib/libPVGIllustration.so" "${PVG_MAIN_BUILD_DIR}/lib/libPVGKnife.so"
  "${PVG_MAIN_BUILD_DIR}/lib/libPVGCutting.so" "${PVG_MAIN_BUILD_DIR}/lib/libPVGTextureSynthesis.so"
  "${PVG_MAIN_BUILD_DIR}/lib/libPVGSketch.so" "${PVG_MAIN_BUILD_DIR}/lib/libPVGTopology.so"
  "${PVG_MAIN_BUILD_DIR}/lib/libPVGRendering.so" "${PVG_MAIN_BUILD_DIR}/lib/libPVGCore.so")

function(pvg_fuzzer name source)
  add_executable(${name} ${source})
  target_compile_definitions(${name} PRIVATE ${ARGN})
  target_link_libraries(${name} PRIVATE pvgfuzzed)
  target_link_options(${name} PRIVATE ${sanitize} -fsanitize=fuzzer)
  # Exported, so that libPVGCore's ITK path calls the instrumented checks of this executable.
  set_target_properties(${name} PROPERTIES BUILD_RPATH "${PVG_MAIN_BUILD_DIR}/lib" ENABLE_EXPORTS ON)
endfunction()

# JSON formats (PVG_FUZZ_FORMAT: 1 stroke, 2 camera, 3 contour stack, 4 sketch script, 5 preset,
# 6 knife script, 7 illustration model).
pvg_fuzzer(fuzz-stroke FuzzJson.cxx PVG_FUZZ_FORMAT=1)
pvg_fuzzer(fuzz-camera FuzzJson.cxx PVG_FUZZ_FORMAT=2)
pvg_fuzzer(fuzz-contour-stack FuzzJson.cxx PVG_FUZZ_FORMAT=3)
pvg_fuzzer(fuzz-sketch-script FuzzJson.cxx PVG_FUZZ_FORMAT=4)
pvg_fuzzer(fuzz-preset FuzzJson.cxx PVG_FUZZ_FORMAT=5)
pvg_fuzzer(fuzz-knife-script FuzzJson.cxx PVG_FUZZ_FORMAT=6)
pvg_fuzzer(fuzz-illustration-model FuzzJson.cxx PVG_FUZZ_FORMAT=7
  "PVG_FUZZ_MODEL_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/../../Data/Illustration\"")
# Volume readers, one per format.
foreach(format nii nii.gz nrrd mha vti vtk slc)
  string(REPLACE "." "-" name "${format}")
  pvg_fuzzer(fuzz-volume-${name} FuzzFile.cxx "PVG_FUZZ_EXTENSION=\".${format}\"" PVG_FUZZ_MESH=0)
endforeach()
# Mesh readers, one per format.
foreach(format ply obj off stl vtp)
  pvg_fuzzer(fuzz-mesh-${format} FuzzFile.cxx "PVG_FUZZ_EXTENSION=\".${format}\"" PVG_FUZZ_MESH=1)
endforeach()
