# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# pvg_add_python_test(<module> <script.py>): runs a Python test with build/bin/pvgpython
# (the build's `pvg` importable), labelled "python", named Python.<module>.<script>.
# A script that exits with 125 has skipped (for example, real data is absent).
function(pvg_add_python_test module script)
  get_filename_component(name "${script}" NAME_WE)
  add_test(NAME "Python.${module}.${name}"
    COMMAND "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}/pvgpython"
            "${CMAKE_CURRENT_SOURCE_DIR}/${script}")
  set_tests_properties("Python.${module}.${name}" PROPERTIES
    LABELS python
    SKIP_RETURN_CODE 125
    ENVIRONMENT "PVG_TEST_TMP=${PROJECT_BINARY_DIR}/Testing/Temporary;PVG_BIN=$<TARGET_FILE:pvg>")
endfunction()
