// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgDataLocator.h"

#include "pvgConfigure.h"

#include <cstdlib>
#include <filesystem>

namespace fs = std::filesystem;

namespace pvg
{
std::vector<std::string> DataSearchPath()
{
  std::vector<std::string> folders;
  std::error_code ec;
  auto add = [&](const fs::path& folder) {
    if (fs::is_directory(folder, ec))
    {
      folders.push_back(fs::weakly_canonical(folder, ec).string());
    }
  };
  if (const char* env = std::getenv("PVG_DATA_PATH"))
  {
    std::string list = env;
    std::size_t start = 0;
    while (start <= list.size())
    {
      const std::size_t end = std::min(list.find(':', start), list.size());
      if (end > start)
      {
        add(list.substr(start, end - start));
      }
      start = end + 1;
    }
  }
  add(PVG_SOURCE_DATA_DIR);
  add(PVG_SHARED_DATA_DIR);
  add(PVG_ITK_EXAMPLES_DATA_DIR);
  // python-nibabel-doc keeps each download in a folder named by a hash.
  const fs::path nibabel("/usr/share/doc/python-nibabel-doc/html/_downloads");
  if (fs::is_directory(nibabel, ec))
  {
    for (const auto& entry : fs::directory_iterator(nibabel, ec))
    {
      if (entry.is_directory(ec))
      {
        add(entry.path());
      }
    }
  }
  return folders;
}

std::string FindDataFile(const std::string& name)
{
  std::error_code ec;
  if (fs::path(name).is_absolute())
  {
    return fs::exists(name, ec) ? name : std::string();
  }
  for (const std::string& folder : DataSearchPath())
  {
    const fs::path candidate = fs::path(folder) / name;
    if (fs::exists(candidate, ec))
    {
      return candidate.string();
    }
  }
  return {};
}

std::string DefaultHeadVolume()
{
  return FindDataFile("KmeansTest_T1UCharRaw.nii.gz");
}

std::string ProjectDataDirectory()
{
  return PVG_SOURCE_DATA_DIR;
}
}
