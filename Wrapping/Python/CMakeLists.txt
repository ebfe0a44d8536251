# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# The Python package `pvg` in the build tree, and the pvgpython launcher.
#
# vtk_module_wrap_python builds one extension module per PVG module into
# ${PVG_PYTHON_SITE}/pvg; this adds the package's __init__.py beside them and a launcher
# build/bin/pvgpython that runs /usr/bin/python3 (the Python Debian's VTK serves) with the
# build's `pvg` importable, as vtkpython and pvpython do.
set(pvg_python_dir "${PROJECT_BINARY_DIR}/${PVG_PYTHON_SITE}")
set(pvg_python_modules "")
foreach(module IN LISTS pvg_wrapped_modules)
  get_property(library_name TARGET "${module}" PROPERTY OUTPUT_NAME)
  if(NOT library_name)
    _vtk_module_get_module_property("${module}" PROPERTY "library_name" VARIABLE library_name)
  endif()
  list(APPEND pvg_python_modules "${library_name}")
endforeach()
list(JOIN pvg_python_modules "\", \"" PVG_PYTHON_MODULE_LIST)
configure_file(pvg/__init__.py.in "${pvg_python_dir}/pvg/__init__.py" @ONLY)

set(PVG_PYTHON_EXECUTABLE "${Python3_EXECUTABLE}")
set(PVG_PYTHONPATH "${pvg_python_dir}")
set(PVG_LIBRARY_DIR "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
configure_file(pvgpython.in "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}/pvgpython"
  @ONLY FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
  WORLD_READ WORLD_EXECUTE)
