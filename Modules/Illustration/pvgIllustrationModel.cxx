// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgIllustrationModel.h"
#include "pvgIllustrationModelParsing.h"

#include "pvgAtomicFile.h"
#include "pvgDataLocator.h"
#include "pvgError.h"
#include "pvgGimpPattern.h"
#include "pvgJsonValue.h"
#include "pvgMeshIO.h"
#include "pvgPointInMesh.h"
#include "pvgPolyDataMesh.h"
#include "pvgSolidRelations.h"
#include "pvgSynthesisVTK.h"

#include <vtkImageData.h>
#include <vtkPolyData.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>

using nlohmann::json;

namespace pvg
{
namespace modelfile
{
[[noreturn]] void Fail(const std::string& source, const std::string& what)
{
  throw InputError(source + ": " + what);
}

const json* Find(const json& object, const char* key)
{
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

std::string String(const json& object, const char* key, const std::string& source,
                   const std::string& field, bool required)
{
  const json* value = Find(object, key);
  if (!value)
  {
    if (required)
    {
      Fail(source, "field '" + field + "' is missing");
    }
    return "";
  }
  if (!value->is_string() || value->get<std::string>().empty())
  {
    Fail(source, "field '" + field + "' must be a non-empty string");
  }
  return value->get<std::string>();
}

}

namespace
{
using modelfile::Fail;
using modelfile::Find;
using modelfile::String;

std::uint64_t Fnv(std::uint64_t hash, const void* data, std::size_t bytes)
{
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i)
  {
    hash = (hash ^ p[i]) * 0x100000001b3ULL;
  }
  return hash;
}

std::uint64_t HashFile(std::uint64_t hash, const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  char buffer[65536];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0)
  {
    hash = Fnv(hash, buffer, static_cast<std::size_t>(in.gcount()));
  }
  return hash;
}

std::uintmax_t FileBytes(const std::string& path)
{
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  return error ? 0 : size;
}

bool IsAncestor(const std::vector<IllustrationRegion>& regions, int ancestor, int region)
{
  for (int r = regions[region].Parent; r >= 0; r = regions[r].Parent)
  {
    if (r == ancestor)
    {
      return true;
    }
  }
  return false;
}

// Nesting: surfaces must not meet; a region lies inside exactly the regions it is declared
// (transitively) inside of.
void CheckNesting(std::vector<IllustrationRegion>& regions, const std::string& source)
{
  const int n = static_cast<int>(regions.size());
  for (int i = 0; i < n; ++i)
  {
    int depth = 0;
    for (int r = regions[i].Parent; r >= 0; r = regions[r].Parent)
    {
      if (++depth > n)
      {
        Fail(source, "region '" + regions[i].Name + "': its 'inside_of' regions form a cycle");
      }
    }
    regions[i].Depth = depth;
  }
  for (int i = 0; i < n; ++i)
  {
    for (int j = i + 1; j < n; ++j)
    {
      const auto a = regions[i].Solid.Bounds(), b = regions[j].Solid.Bounds();
      const bool boxesMeet = a[0] <= b[1] && b[0] <= a[1] && a[2] <= b[3] && b[2] <= a[3] &&
        a[4] <= b[5] && b[4] <= a[5];
      if (boxesMeet && SurfacesIntersect(regions[i].Solid, regions[j].Solid))
      {
        Fail(source,
             "regions '" + regions[i].Name + "' and '" + regions[j].Name +
               "' intersect (their surfaces cross or touch)");
      }
    }
  }
  for (int i = 0; i < n; ++i)
  {
    const Vec3 probe = regions[i].Surface.Points.front();
    for (int j = 0; j < n; ++j)
    {
      if (i == j)
      {
        continue;
      }
      const bool inside = PointInsideMesh(regions[j].Surface, probe);
      const bool declared = IsAncestor(regions, j, i);
      if (inside && !declared)
      {
        Fail(source,
             "region '" + regions[i].Name + "' lies inside '" + regions[j].Name +
               "' but is not declared inside_of it");
      }
      if (!inside && declared)
      {
        Fail(source,
             "region '" + regions[i].Name + "' is declared inside_of '" + regions[j].Name +
               "' but does not lie inside it");
      }
    }
  }
}
}

const char* TextureTypeName(TextureType type)
{
  switch (type)
  {
    case TextureType::Layered:
      return "layered";
    case TextureType::Oriented:
      return "oriented";
    default:
      return "isotropic";
  }
}

std::array<double, 6> IllustrationModel::Bounds() const
{
  std::array<double, 6> bounds{ 0, -1, 0, -1, 0, -1 };
  for (std::size_t i = 0; i < this->Regions.size(); ++i)
  {
    const auto b = this->Regions[i].Solid.Bounds();
    for (int k = 0; k < 3; ++k)
    {
      bounds[2 * k] = i ? std::min(bounds[2 * k], b[2 * k]) : b[2 * k];
      bounds[2 * k + 1] = i ? std::max(bounds[2 * k + 1], b[2 * k + 1]) : b[2 * k + 1];
    }
  }
  return bounds;
}

int IllustrationModel::FindRegion(const std::string& name) const
{
  for (std::size_t i = 0; i < this->Regions.size(); ++i)
  {
    if (this->Regions[i].Name == name)
    {
      return static_cast<int>(i);
    }
  }
  return -1;
}

std::string ResolveModelPath(const std::string& spec, const std::string& baseDirectory,
                             const std::string& source, const std::string& field)
{
  if (spec.rfind("gimp:", 0) == 0)
  {
    const std::string found = FindGimpPattern(spec.substr(5));
    if (found.empty())
    {
      Fail(source,
           "field '" + field + "': GIMP pattern '" + spec.substr(5) +
             "' is not installed (Debian's gimp-data, or set PVG_GIMP_PATTERNS)");
    }
    return found;
  }
  if (spec.rfind("data:", 0) == 0)
  {
    const std::string found = FindDataFile(spec.substr(5));
    if (found.empty())
    {
      Fail(source,
           "field '" + field + "': data file '" + spec.substr(5) +
             "' was not found (see 'pvg locate')");
    }
    return found;
  }
  const std::filesystem::path path(spec);
  if (path.is_absolute() || baseDirectory.empty())
  {
    return path.string();
  }
  return (std::filesystem::path(baseDirectory) / path).string();
}

SynthesisImage ReadModelImage(const std::string& path)
{
  const vtkSmartPointer<vtkImageData> data = ReadExemplarImage(path);
  const SynthesisImage bottomUp = SynthesisImageFromVTK(data, path);
  SynthesisImage image(bottomUp.Width, bottomUp.Height, bottomUp.Channels);
  const std::size_t row = static_cast<std::size_t>(image.Width) * image.Channels;
  for (int y = 0; y < image.Height; ++y)
  {
    std::copy_n(bottomUp.Values.data() + (image.Height - 1 - y) * row, row,
                image.Values.data() + y * row);
  }
  return image;
}

IllustrationModel ParseIllustrationModel(const std::string& text, const std::string& source,
                                         const std::string& baseDirectory)
{
  const json document = ParseJson(text, source);
  if (!document.is_object())
  {
    Fail(source, "an illustration model must be a JSON object");
  }
  if (String(document, "format", source, "format") != "pvg-illustration")
  {
    Fail(source, "field 'format' must be \"pvg-illustration\"");
  }
  if (!Find(document, "version") ||
      JsonInteger(document["version"], source, "version", 1, 1000) != 1)
  {
    Fail(source, "field 'version' must be 1");
  }
  const json* regions = Find(document, "regions");
  if (!regions || !regions->is_array() || regions->empty() ||
      regions->size() > modelfile::MaximumRegions)
  {
    Fail(source,
         "field 'regions' must be an array of 1 to " + std::to_string(modelfile::MaximumRegions) +
           " regions");
  }
  IllustrationModel model;
  std::uint64_t digest = Fnv(0xcbf29ce484222325ULL, text.data(), text.size());
  model.BytesOnDisk = text.size();
  std::vector<std::string> parents;
  std::set<std::string> names;
  for (std::size_t i = 0; i < regions->size(); ++i)
  {
    const std::string field = "regions[" + std::to_string(i) + "]";
    const json& r = (*regions)[i];
    if (!r.is_object())
    {
      Fail(source, "field '" + field + "' must be an object");
    }
    IllustrationRegion region;
    region.Name = String(r, "name", source, field + ".name");
    if (!names.insert(region.Name).second)
    {
      Fail(source, "two regions are named '" + region.Name + "'");
    }
    const std::string where = "region '" + region.Name + "'";
    region.Mesh = String(r, "mesh", source, field + ".mesh");
    region.MeshPath = ResolveModelPath(region.Mesh, baseDirectory, source, field + ".mesh");
    parents.push_back(String(r, "inside_of", source, field + ".inside_of", false));
    const json* texture = Find(r, "texture");
    if (!texture)
    {
      Fail(source, where + " has no texture (field '" + field + ".texture')");
    }
    try
    {
      const vtkSmartPointer<vtkPolyData> data = ReadMesh(region.MeshPath);
      region.Solid =
        SolidMesh::FromIndexedMesh(IndexedMeshFromPolyData(data, region.MeshPath), region.MeshPath);
    }
    catch (const InputError& e)
    {
      Fail(source, where + ": " + e.what());
    }
    region.Surface = region.Solid.ToIndexedMesh();
    region.Texture = modelfile::ParseTexture(*texture, source, field + ".texture", baseDirectory);
    for (const std::string* file :
         { &region.MeshPath, &region.Texture.ImagePath, &region.Texture.LabelsPath })
    {
      if (!file->empty())
      {
        digest = HashFile(digest, *file);
        model.BytesOnDisk += FileBytes(*file);
      }
    }
    model.Regions.push_back(std::move(region));
  }
  for (std::size_t i = 0; i < parents.size(); ++i)
  {
    if (parents[i].empty())
    {
      continue;
    }
    model.Regions[i].Parent = model.FindRegion(parents[i]);
    if (model.Regions[i].Parent < 0)
    {
      Fail(source,
           "region '" + model.Regions[i].Name + "': 'inside_of' names an unknown region '" +
             parents[i] + "'");
    }
    if (model.Regions[i].Parent == static_cast<int>(i))
    {
      Fail(source, "region '" + model.Regions[i].Name + "' cannot lie inside_of itself");
    }
  }
  for (IllustrationRegion& region : model.Regions)
  {
    RegionTexture& t = region.Texture;
    for (ModelBound* bound : { &t.Upper, &t.Lower })
    {
      if (t.Type == TextureType::Layered && !bound->Surface.empty())
      {
        bound->SurfaceRegion = model.FindRegion(bound->Surface);
        if (bound->SurfaceRegion < 0)
        {
          Fail(source,
               "region '" + region.Name + "': a layered bound names an unknown surface '" +
                 bound->Surface + "'");
        }
      }
    }
  }
  CheckNesting(model.Regions, source);
  model.Digest = digest;
  return model;
}

IllustrationModel ReadIllustrationModel(const std::string& path)
{
  const std::string text = ReadTextFile(path);
  IllustrationModel model =
    ParseIllustrationModel(text, path, std::filesystem::path(path).parent_path().string());
  model.Path = path;
  return model;
}

std::array<double, 3> ReferenceMeanColour(const RegionTexture& t)
{
  std::array<double, 3> sum{ 0, 0, 0 };
  const SynthesisImage& ref = t.Reference;
  std::size_t n = 0;
  for (int y = 0; y < ref.Height; ++y)
  {
    for (int x = 0; x < ref.Width; ++x)
    {
      const bool used = t.Type == TextureType::Layered ||
        (x >= t.Rect[0] && x < t.Rect[2] && y >= t.Rect[1] && y < t.Rect[3]);
      if (!used)
      {
        continue;
      }
      const float* p = ref.Pixel(x, y);
      for (int k = 0; k < 3; ++k)
      {
        sum[k] += p[ref.Channels >= 3 ? k : 0] / 255.0;
      }
      ++n;
    }
  }
  for (double& v : sum)
  {
    v /= static_cast<double>(std::max<std::size_t>(1, n));
  }
  return sum;
}
}
