# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# Tests beside the code: C++ (GoogleTest units on the cores) and Python (the filters).
add_subdirectory(Cxx)
add_subdirectory(Python)
