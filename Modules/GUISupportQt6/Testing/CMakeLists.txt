# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# PVG::GUISupportQt6: the adapter tested in a real Qt6 window (needs an X server: xvfb-run).
add_subdirectory(Cxx)
