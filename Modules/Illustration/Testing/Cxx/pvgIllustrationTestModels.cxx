// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgIllustrationTestModels.h"

#include "pvgCuttingTestMeshes.h"
#include "pvgMeshIO.h"
#include "pvgPolyDataMesh.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace pvg
{
namespace test
{
std::string ScratchFolder(const std::string& name)
{
  const char* base = std::getenv("PVG_TEST_TMP");
  std::filesystem::path folder =
    std::filesystem::path(base ? base : std::filesystem::temp_directory_path().string()) /
    ("illustration-" + name);
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder.string();
}

void WritePLY(const std::string& path, const IndexedMesh& mesh)
{
  vtkNew<vtkPolyData> data;
  IndexedMeshToPolyData(mesh, data);
  WriteMesh(path, data);
}

void WritePNG(const std::string& path, const SynthesisImage& image)
{
  vtkNew<vtkImageData> data;
  data->SetDimensions(image.Width, image.Height, 1);
  vtkNew<vtkUnsignedCharArray> pixels;
  pixels->SetNumberOfComponents(image.Channels);
  pixels->SetNumberOfTuples(static_cast<vtkIdType>(image.PixelCount()));
  for (int y = 0; y < image.Height; ++y)
  {
    for (int x = 0; x < image.Width; ++x)
    {
      for (int c = 0; c < image.Channels; ++c)
      {
        // VTK rows run bottom-up.
        pixels->SetTypedComponent(static_cast<vtkIdType>(image.Height - 1 - y) * image.Width + x, c,
                                  static_cast<unsigned char>(std::lround(image.Pixel(x, y)[c])));
      }
    }
  }
  data->GetPointData()->SetScalars(pixels);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(data);
  writer->SetFileName(path.c_str());
  writer->Write();
}

namespace
{
double Hash(std::uint64_t seed, int x, int y)
{
  std::uint64_t h = seed * 0x9e3779b97f4a7c15ULL ^ (static_cast<std::uint64_t>(x) << 32) ^
    static_cast<std::uint64_t>(static_cast<std::uint32_t>(y));
  h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ULL;
  h = (h ^ (h >> 27)) * 0x94d049bb133111ebULL;
  h ^= h >> 31;
  return static_cast<double>(h >> 11) / 9007199254740992.0;
}

double ValueNoise(std::uint64_t seed, double x, double y)
{
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  const double fx = x - x0, fy = y - y0;
  const double sx = fx * fx * (3 - 2 * fx), sy = fy * fy * (3 - 2 * fy);
  const double a = Hash(seed, x0, y0), b = Hash(seed, x0 + 1, y0);
  const double c = Hash(seed, x0, y0 + 1), d = Hash(seed, x0 + 1, y0 + 1);
  return (1 - sy) * ((1 - sx) * a + sx * b) + sy * ((1 - sx) * c + sx * d);
}
}

SynthesisImage NoiseImage(int width, int height, std::uint64_t seed)
{
  SynthesisImage image(width, height, 3);
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      const double v =
        0.6 * ValueNoise(seed, x / 6.0, y / 6.0) + 0.4 * ValueNoise(seed + 1, x / 2.0, y / 2.0);
      float* p = image.Pixel(x, y);
      p[0] = static_cast<float>(std::round(60 + 150 * v));
      p[1] = static_cast<float>(std::round(90 + 140 * v));
      p[2] = static_cast<float>(std::round(40 + 60 * v));
    }
  }
  return image;
}

SynthesisImage BandImage(int width, int height, int upper, int lower, int bands)
{
  SynthesisImage image(width, height, 3);
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      const double depth = (y + 0.5 - upper) / static_cast<double>(lower - upper);
      const int band = std::clamp(static_cast<int>(std::floor(depth * bands)), 0, bands - 1);
      float* p = image.Pixel(x, y);
      p[0] = static_cast<float>(20 + 20 * band);
      p[1] = static_cast<float>(std::round(40 + 180 * ValueNoise(7, x / 3.0, y / 3.0)));
      p[2] = static_cast<float>(std::round(40 + 180 * ValueNoise(8, x / 2.0, y / 2.0)));
    }
  }
  return image;
}

int BandOfRed(float red, int bands)
{
  const int band = static_cast<int>(std::lround((red - 20.0f) / 20.0f));
  return band >= 0 && band < bands ? band : -1;
}

EggSectionCounts CountEggSection(const IllustrationModel& model, const IllustrationSection& s,
                                 int bands)
{
  EggSectionCounts n;
  for (std::size_t i = 0; i < s.Region.size(); ++i)
  {
    if (s.Region[i] < 0)
    {
      n.SourceOutside += s.SourceX[i] != -1;
      continue;
    }
    ++n.Region;
    if (s.SourceX[i] < 0)
    {
      ++n.Unfilled;
      continue;
    }
    const SynthesisImage& ref = model.Regions[s.Region[i]].Texture.Reference;
    const float* p = ref.Pixel(s.SourceX[i], s.SourceY[i]);
    const float* c = &s.Colour.Values[3 * i];
    n.Copies += p[0] == c[0] && p[1] == c[1] && p[2] == c[2];
    if (s.Region[i] == 1)
    {
      // Layered faithfulness: the source's band within one band of the target depth's.
      ++n.Yolk;
      const int target =
        std::clamp(static_cast<int>(std::floor(s.Control[i] * bands)), 0, bands - 1);
      const int band = BandOfRed(c[0], bands);
      n.Within += band >= 0 && std::abs(band - target) <= 1;
    }
  }
  return n;
}

EggFiles WriteEgg(const std::string& folder, const SynthesisImage& whiteImage,
                  const SynthesisImage& yolkImage, double yolk, const std::string& extra)
{
  EggFiles files;
  files.Folder = folder;
  WritePLY(folder + "/white.ply", Sphere(1.0, 24, 48));
  WritePLY(folder + "/yolk.ply", Sphere(yolk, 16, 32));
  WritePNG(folder + "/white.png", whiteImage);
  WritePNG(folder + "/yolk.png", yolkImage);
  const int w = yolkImage.Width, h = yolkImage.Height;
  const std::string text = std::string("{\"format\": \"pvg-illustration\", \"version\": 1,\n") +
    " \"regions\": [\n" + "  {\"name\": \"white\", \"mesh\": \"white.ply\",\n" +
    "   \"texture\": {\"type\": \"isotropic\", \"image\": \"white.png\", \"rect\": [0, 0, " +
    std::to_string(whiteImage.Width) + ", " + std::to_string(whiteImage.Height) + "]}},\n" +
    "  {\"name\": \"yolk\", \"mesh\": \"yolk.ply\", \"inside_of\": \"white\",\n" +
    "   \"texture\": {\"type\": \"layered\", \"image\": \"yolk.png\",\n" +
    "    \"image_upper\": [[0, 4], [" + std::to_string(w) + ", 4]],\n" +
    "    \"image_lower\": [[0, " + std::to_string(h - 4) + "], [" + std::to_string(w) + ", " +
    std::to_string(h - 4) + "]],\n" + "    \"upper\": {\"surface\": \"yolk\"},\n" +
    "    \"lower\": {\"polyline\": [[0, 0, -0.02], [0, 0, 0.02]]}" + extra + "}}]}\n";
  files.Model = folder + "/egg.json";
  std::ofstream(files.Model) << text;
  return files;
}

SynthesisImage DotsImage(int width, int height, std::uint64_t seed)
{
  SynthesisImage image = NoiseImage(width, height, seed);
  for (float& v : image.Values)
  {
    v = 170.0f + 0.3f * (v - 128.0f);
  }
  std::uint64_t state = seed * 0x9e3779b97f4a7c15ULL + 1;
  const auto next = [&state]() {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  const int discs = width * height / 40;
  for (int d = 0; d < discs; ++d)
  {
    const double cx = next() * width, cy = next() * height, r = 1.5 + 1.5 * next();
    const float shade = static_cast<float>(40 + 50 * next());
    for (int y = std::max(0, static_cast<int>(cy - r - 1));
         y <= std::min(height - 1, static_cast<int>(cy + r + 1)); ++y)
    {
      for (int x = std::max(0, static_cast<int>(cx - r - 1));
           x <= std::min(width - 1, static_cast<int>(cx + r + 1)); ++x)
      {
        if (std::hypot(x + 0.5 - cx, y + 0.5 - cy) <= r)
        {
          float* p = image.Pixel(x, y);
          p[0] = shade + 30;
          p[1] = shade;
          p[2] = shade;
        }
      }
    }
  }
  return image;
}

EggFiles WriteFibreBall(const std::string& folder, const SynthesisImage& image,
                        const std::vector<FlowArrow>& arrows)
{
  EggFiles files;
  files.Folder = folder;
  WritePLY(folder + "/meat.ply", Sphere(1.0, 24, 48));
  WritePNG(folder + "/fibres.png", image);
  std::string text = "{\"format\": \"pvg-illustration\", \"version\": 1, \"regions\": [\n"
                     " {\"name\": \"meat\", \"mesh\": \"meat.ply\", \"texture\": {\"type\": "
                     "\"oriented\", \"image\": \"fibres.png\", \"rect\": [0, 0, " +
    std::to_string(image.Width) + ", " + std::to_string(image.Height) + "],\n  \"arrows\": [";
  for (std::size_t i = 0; i < arrows.size(); ++i)
  {
    const FlowArrow& a = arrows[i];
    text += std::string(i ? ",\n   " : "") + "{\"at\": [" + std::to_string(a.At[0]) + ", " +
      std::to_string(a.At[1]) + ", " + std::to_string(a.At[2]) + "], \"direction\": [" +
      std::to_string(a.Direction[0]) + ", " + std::to_string(a.Direction[1]) + ", " +
      std::to_string(a.Direction[2]) + "]}";
  }
  text += "]}}]}\n";
  files.Model = folder + "/meat.json";
  std::ofstream(files.Model) << text;
  return files;
}

Stroke EggStroke(double y)
{
  const Camera camera = TopCamera({ 0, 0, 0 }, 1.5);
  return WorldLineStroke(camera, -1.4, y, 1.4, y, 20);
}
}
}
