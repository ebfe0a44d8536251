# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
add_subdirectory(Cxx)
add_subdirectory(Python)
