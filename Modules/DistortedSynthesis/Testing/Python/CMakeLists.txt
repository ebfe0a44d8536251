# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# Python tests of PVG::DistortedSynthesis (label python).
pvg_add_python_test(DistortedSynthesis TestDistortedSynthesis.py)
