# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# PVG: Practical Volume Graphics.
# Builds the modules under Modules/ with VTK's module system against the installed VTK 9.1,
# wraps them for Python into the package `pvg`, and builds the `pvg` CLI and `pvg-studio`.
cmake_minimum_required(VERSION 3.16)
project(PVG VERSION 0.1.0 LANGUAGES C CXX) # C: Debian's VTK links MPI::MPI_C

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(PVG_CCACHE ccache)
if(PVG_CCACHE)
  set(CMAKE_C_COMPILER_LAUNCHER "${PVG_CCACHE}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${PVG_CCACHE}")
endif()

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)

option(BUILD_SHARED_LIBS "Build PVG modules as shared libraries (needed for Python wrapping)" ON)
option(PVG_BUILD_TESTING "Build PVG's tests" ON)
option(PVG_BUILD_STUDIO "Build the Qt6 studio pvg-studio" ON)
option(PVG_BUILD_BENCHMARKS "Build the Google Benchmark target pvg-benchmarks" ON)

find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development)
# Always list COMPONENTS: without them Debian's VTK config asks for Qt5.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonColor CommonComputationalGeometry CommonCore CommonDataModel CommonExecutionModel
  CommonMath CommonMisc CommonSystem CommonTransforms
  FiltersCore FiltersGeneral FiltersGeometry FiltersModeling FiltersSources FiltersExtraction
  ImagingCore ImagingGeneral ImagingMath ImagingMorphological ImagingStatistics
  IOCore IOGeometry IOImage IOLegacy IOPLY IOXML
  InteractionStyle InteractionWidgets
  RenderingAnnotation RenderingCore RenderingFreeType RenderingOpenGL2 RenderingUI
  RenderingVolume RenderingVolumeOpenGL2
  TestingCore TestingRendering
  WrappingPythonCore)
find_package(ITK 5.2 REQUIRED COMPONENTS
  ITKCommon ITKIOImageBase ITKIONIFTI ITKIONRRD ITKIOMeta ITKIOGDCM)
find_package(nlohmann_json 3 REQUIRED)
# CGAL 5.5 (header-only; GMP and MPFR for its exact kernel): PVG::Cutting's corefinement.
find_package(CGAL 5.5 REQUIRED)

if(PVG_BUILD_TESTING)
  enable_testing()
  include(CTest)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # Baselines are plain PNGs committed beside each module; VTK's test macros still
  # route them through ExternalData, which wants an object store to exist.
  set(ExternalData_OBJECT_STORES "${PROJECT_BINARY_DIR}/ExternalData/Objects")
  set(ExternalData_URL_TEMPLATES "")
  include(ExternalData)
  include("${PROJECT_SOURCE_DIR}/CMake/pvgTesting.cmake")
  file(MAKE_DIRECTORY "${PROJECT_BINARY_DIR}/Testing/Temporary")
endif()

# Where tests and the applications find real data that the project does not ship.
set(PVG_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
  "Folder of shared real data sets (../shared/data)")
set(PVG_ITK_EXAMPLES_DATA_DIR "/usr/share/doc/insighttoolkit5-examples/examples/Data" CACHE PATH
  "Folder of insighttoolkit5-examples data (default head MRI)")
set(PVG_DATA_DIR "${PROJECT_SOURCE_DIR}/Data")

vtk_module_find_modules(pvg_module_files "${PROJECT_SOURCE_DIR}/Modules")
set(pvg_requested_modules PVG::Core PVG::Rendering PVG::Segmentation PVG::Topology PVG::Sketch
  PVG::TextureSynthesis PVG::DistortedSynthesis PVG::Cutting PVG::Illustration PVG::Knife PVG::Interaction)
set(pvg_rejected_modules "")
if(PVG_BUILD_STUDIO)
  find_package(Qt6 6.2 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets)
  list(APPEND pvg_requested_modules PVG::GUISupportQt6)
else()
  list(APPEND pvg_rejected_modules PVG::GUISupportQt6)
endif()
# Developers may leave modules out of a build (e.g. -DPVG_SKIP_MODULES=PVG::Interaction).
set(PVG_SKIP_MODULES "" CACHE STRING "PVG modules to leave out of this build")
foreach(skipped IN LISTS PVG_SKIP_MODULES)
  list(REMOVE_ITEM pvg_requested_modules "${skipped}")
  list(APPEND pvg_rejected_modules "${skipped}")
endforeach()
vtk_module_scan(
  MODULE_FILES     ${pvg_module_files}
  REQUEST_MODULES  ${pvg_requested_modules}
  REJECT_MODULES   ${pvg_rejected_modules}
  PROVIDES_MODULES pvg_modules
  ENABLE_TESTS     ${PVG_BUILD_TESTING})

vtk_module_build(
  MODULES             ${pvg_modules}
  INSTALL_EXPORT      PVG
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/pvg"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/pvg"
  TEST_DIRECTORY_NAME "Testing"
  TEST_DATA_TARGET    PVGData
  TEST_INPUT_DATA_DIRECTORY  "${PROJECT_SOURCE_DIR}/Testing/Data"
  TEST_OUTPUT_DATA_DIRECTORY "${PROJECT_BINARY_DIR}/ExternalData/Testing"
  TEST_OUTPUT_DIRECTORY      "${PROJECT_BINARY_DIR}/Testing/Temporary"
  VERSION             "${PROJECT_VERSION}"
  SOVERSION           "1")

# Python package `pvg`: one extension module per wrapped PVG module, plus pvg/__init__.py.
set(PVG_PYTHON_SITE "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages")
set(pvg_wrapped_modules ${pvg_modules})
list(REMOVE_ITEM pvg_wrapped_modules PVG::GUISupportQt6)
vtk_module_wrap_python(
  MODULES             ${pvg_wrapped_modules}
  PYTHON_PACKAGE      "pvg"
  MODULE_DESTINATION  "${PVG_PYTHON_SITE}"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/pvg"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  INSTALL_EXPORT      PVGPython
  BUILD_STATIC        OFF
  INSTALL_HEADERS     OFF
  TARGET              PVG::Python)
add_subdirectory(Wrapping/Python)

add_subdirectory(Applications/pvg)
if(PVG_BUILD_STUDIO)
  add_subdirectory(Applications/Studio)
endif()
if(PVG_BUILD_TESTING)
  add_subdirectory(Testing)
endif()

if(PVG_BUILD_TESTING)
  # Links the committed baseline PNGs into the build tree for VTK's image tests.
  ExternalData_Add_Target(PVGData)
endif()
