# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# Python tests of PVG::Interaction through the pvgpython launcher (label "python").
pvg_add_python_test(Interaction TestStrokeStyle.py)
pvg_add_python_test(Interaction TestKnifeStyle.py)
