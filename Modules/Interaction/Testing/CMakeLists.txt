# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# Tests beside the code: C++ (event replay and a regression image) and Python.
add_subdirectory(Cxx)
add_subdirectory(Python)
