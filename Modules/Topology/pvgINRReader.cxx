// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgINRReader.h"

#include "pvgError.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>

#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <memory>
#include <sstream>

namespace pvg
{
bool IsINRPath(const std::string& path)
{
  auto ends = [&](const std::string& suffix) {
    return path.size() >= suffix.size() &&
      path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  return ends(".inr") || ends(".inr.gz");
}

vtkSmartPointer<vtkImageData> ReadINRImage(const std::string& path)
{
  std::unique_ptr<gzFile_s, int (*)(gzFile)> file(gzopen(path.c_str(), "rb"), gzclose);
  if (!file)
  {
    throw InputError(path + ": cannot open");
  }
  std::string header;
  char block[256];
  while (header.find("##}") == std::string::npos)
  {
    if (gzread(file.get(), block, 256) != 256 || header.size() > 64 * 256)
    {
      throw InputError(path + ": not an INRIMAGE-4 file (no header end)");
    }
    header.append(block, 256);
    if (header.rfind("#INRIMAGE-4#{", 0) != 0)
    {
      throw InputError(path + ": not an INRIMAGE-4 file");
    }
  }
  std::map<std::string, std::string> fields;
  std::istringstream lines(header.substr(13, header.find("##}") - 13));
  std::string line;
  while (std::getline(lines, line))
  {
    const auto eq = line.find('=');
    if (eq != std::string::npos && line[0] != '#')
    {
      fields[line.substr(0, eq)] = line.substr(eq + 1);
    }
  }
  auto integer = [&](const std::string& name, int fallback) {
    auto it = fields.find(name);
    return it == fields.end() ? fallback : std::atoi(it->second.c_str());
  };
  auto real = [&](const std::string& name, double fallback) {
    auto it = fields.find(name);
    return it == fields.end() ? fallback : std::atof(it->second.c_str());
  };
  const int nx = integer("XDIM", 0), ny = integer("YDIM", 0), nz = integer("ZDIM", 1),
            nv = integer("VDIM", 1);
  const std::string type = fields.count("TYPE") ? fields["TYPE"] : "unsigned fixed";
  const int bits = integer("PIXSIZE", 8);
  const std::string cpu = fields.count("CPU") ? fields["CPU"] : "decm";
  if (nx <= 0 || ny <= 0 || nz <= 0 || nv <= 0)
  {
    throw InputError(path + ": bad INR dimensions");
  }
  int vtkType = -1;
  if (type == "unsigned fixed")
  {
    vtkType = bits == 8 ? VTK_UNSIGNED_CHAR
      : bits == 16      ? VTK_UNSIGNED_SHORT
      : bits == 32      ? VTK_UNSIGNED_INT
                        : -1;
  }
  else if (type == "signed fixed")
  {
    vtkType = bits == 8 ? VTK_SIGNED_CHAR : bits == 16 ? VTK_SHORT : bits == 32 ? VTK_INT : -1;
  }
  else if (type == "float")
  {
    vtkType = bits == 32 ? VTK_FLOAT : bits == 64 ? VTK_DOUBLE : -1;
  }
  if (vtkType < 0)
  {
    throw InputError(path + ": INR voxel type '" + type + "' with " + std::to_string(bits) +
                     " bits is not supported");
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, ny, nz);
  image->SetSpacing(real("VX", 1.0), real("VY", 1.0), real("VZ", 1.0));
  image->SetOrigin(real("XO", 0.0), real("YO", 0.0), real("ZO", 0.0));
  image->AllocateScalars(vtkType, nv);
  const std::size_t bytes = std::size_t(nx) * ny * nz * nv * (bits / 8);
  char* data = static_cast<char*>(image->GetScalarPointer());
  std::size_t done = 0;
  while (done < bytes)
  {
    const unsigned chunk = unsigned(std::min<std::size_t>(bytes - done, 1u << 30));
    const int got = gzread(file.get(), data + done, chunk);
    if (got <= 0)
    {
      throw InputError(path + ": truncated INR data");
    }
    done += std::size_t(got);
  }
  const bool bigEndian = cpu == "sun" || cpu == "sgi";
  const int width = bits / 8;
  if (bigEndian && width > 1)
  {
    for (std::size_t i = 0; i < bytes; i += std::size_t(width))
    {
      std::reverse(data + i, data + i + width);
    }
  }
  image->GetPointData()->GetScalars()->SetName("ImageFile");
  return image;
}
}
