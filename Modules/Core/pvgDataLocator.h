// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgDataLocator.h
 * @brief Finds data sets PVG uses but does not ship: Debian's data packages and ../shared/data.
 *
 * Search order: the folders in the environment variable PVG_DATA_PATH (colon-separated), the
 * project's Data/ folder, ../shared/data beside the source tree, the insighttoolkit5-examples
 * data folder, and python-nibabel-doc's download folders.
 */
#ifndef pvgDataLocator_h
#define pvgDataLocator_h

#include "PVGCoreModule.h"

#include <string>
#include <vector>

namespace pvg
{
/// The full path of a data file found by name (or relative path), or "" when absent.
PVGCORE_EXPORT std::string FindDataFile(const std::string& name);

/// The folders FindDataFile searches, in order (existing ones only).
PVGCORE_EXPORT std::vector<std::string> DataSearchPath();

/// The default data set: the ITK example T1 head MRI (KmeansTest_T1UCharRaw.nii.gz), or "".
PVGCORE_EXPORT std::string DefaultHeadVolume();

/// The project's own Data/ folder in the source tree.
PVGCORE_EXPORT std::string ProjectDataDirectory();
}

#endif
