// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// pvg locate: the full path of a data set PVG uses but does not ship (Debian's data packages,
// ../shared/data), so that scripts can name data by file name alone.
#include "pvgCommand.h"
#include "pvgCommandLine.h"
#include "pvgDataLocator.h"
#include "pvgError.h"

#include <iostream>

namespace
{
const char* Usage =
  "usage: pvg locate NAME\n\n"
  "Prints the full path of the data file NAME (a file name or a relative path), searched in\n"
  "$PVG_DATA_PATH (colon-separated), the project's Data/ folder, ../shared/data, the\n"
  "insighttoolkit5-examples data and python-nibabel-doc's downloads. Exits 2 if not found.\n\n"
  "  pvg locate KmeansTest_T1UCharRaw.nii.gz\n";

int Locate(const pvg::cli::Arguments& args)
{
  const pvg::cli::ParsedArguments parsed(args, {}, {});
  parsed.ExpectPositionals(1, 1, "NAME (see 'pvg locate --help')");
  const std::string name = parsed.Positionals().front();
  const std::string path = pvg::FindDataFile(name);
  if (path.empty())
  {
    std::string folders;
    for (const std::string& folder : pvg::DataSearchPath())
    {
      folders += (folders.empty() ? "" : ", ") + folder;
    }
    throw pvg::InputError(name + ": not found (searched " +
                          (folders.empty() ? "nothing" : folders) + ")");
  }
  std::cout << path << "\n";
  return pvg::cli::ExitSuccess;
}

const pvg::cli::Registration LocateRegistration({ "locate",
                                                  "print the full path of a data set found by name",
                                                  Usage, Locate });
}
