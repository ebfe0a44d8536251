# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
# Cross-module tests: the CLI end to end (label "e2e"), Python (label "python"), benchmarks.
add_subdirectory(E2E)
if(PVG_BUILD_BENCHMARKS)
  add_subdirectory(Benchmarks)
endif()
