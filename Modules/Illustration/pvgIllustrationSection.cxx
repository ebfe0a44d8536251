// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgIllustrationSection.h"

#include "pvgIllustrationPatch.h"

#include "pvgError.h"
#include "pvgJsonFormats.h"
#include "pvgStrokeCutSurface.h"
#include "pvgTextureSynthesis.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace pvg
{
namespace
{
double SecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::uint64_t Mix(std::uint64_t x) // splitmix64's finaliser
{
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// The colour channels of an image without alpha (grey+alpha -> grey, RGBA -> RGB).
SynthesisImage WithoutAlpha(const SynthesisImage& image)
{
  if (image.Channels != 2 && image.Channels != 4)
  {
    return image;
  }
  const int c = image.Channels - 1;
  SynthesisImage out(image.Width, image.Height, c);
  for (std::size_t i = 0; i < image.PixelCount(); ++i)
  {
    std::copy_n(image.Values.data() + i * image.Channels, c, out.Values.data() + i * c);
  }
  return out;
}

SynthesisImage Crop(const SynthesisImage& image, int x0, int y0, int x1, int y1)
{
  SynthesisImage out(x1 - x0, y1 - y0, image.Channels);
  for (int y = y0; y < y1; ++y)
  {
    std::copy_n(image.Pixel(x0, y), static_cast<std::size_t>(x1 - x0) * image.Channels,
                out.Pixel(0, y - y0));
  }
  return out;
}

std::vector<unsigned char> ResampleMask(const std::vector<unsigned char>& mask, int w, int h,
                                        int ow, int oh, double scale)
{
  std::vector<unsigned char> out(static_cast<std::size_t>(ow) * oh);
  for (int y = 0; y < oh; ++y)
  {
    for (int x = 0; x < ow; ++x)
    {
      const int sx = std::clamp(static_cast<int>((x + 0.5) / scale), 0, w - 1);
      const int sy = std::clamp(static_cast<int>((y + 0.5) / scale), 0, h - 1);
      out[static_cast<std::size_t>(y) * ow + x] = mask[static_cast<std::size_t>(sy) * w + sx];
    }
  }
  return out;
}

// Oriented guidance on the section (dissertation, section 4.4.3): per pixel of the mask its
// slant bin as a control value ((bin + 0.5) / bins, the slices' levels) and the flow projected
// onto the section as the direction of the reference's x axis. The section's axes at a pixel
// are central differences of the grid's points.
void OrientedGuidanceImages(const FlowField& flow, const SectionGrid& grid,
                            const std::vector<unsigned char>& mask, int bins,
                            SynthesisImage& control, SynthesisImage& direction,
                            std::size_t& singular)
{
  const int W = grid.Width(), H = grid.Height();
  control = SynthesisImage(W, H, 1, 0.5f / bins);
  direction = SynthesisImage(W, H, 2);
  std::vector<unsigned char> random(static_cast<std::size_t>(W) * H, 0);
  vtkSMPTools::For(0, H, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
    {
      for (int x = 0; x < W; ++x)
      {
        const std::size_t i = static_cast<std::size_t>(y) * W + x;
        float* d = direction.Values.data() + 2 * i;
        d[0] = 1.0f;
        d[1] = 0.0f;
        if (!mask[i])
        {
          continue;
        }
        const double cx = x + 0.5, cy = y + 0.5;
        const Vec3 ex = Normalized(Sub(grid.PointAt(cx + 0.5, cy), grid.PointAt(cx - 0.5, cy)));
        const Vec3 ey = Normalized(Sub(grid.PointAt(cx, cy + 0.5), grid.PointAt(cx, cy - 0.5)));
        const OrientedTarget t = OrientedTargetAt(flow, grid.PointAt(cx, cy), ex, ey, bins - 1);
        control.Values[i] = static_cast<float>((t.Bin + 0.5) / bins);
        d[0] = t.DirectionX;
        d[1] = t.DirectionY;
        random[i] = t.Singular;
      }
    }
  });
  singular = static_cast<std::size_t>(std::count(random.begin(), random.end(), 1));
}

// The coarse preview's guidance: evaluated at each step x step block's first pixel (the pixel
// the coarse level's direction is sampled at), repeated over the block.
void CoarseOrientedGuidance(const FlowField& flow, const SectionGrid& grid,
                            const std::vector<unsigned char>& mask, int bins, int step,
                            SynthesisImage& control, SynthesisImage& direction,
                            std::size_t& singular)
{
  const int W = grid.Width(), H = grid.Height();
  // Anchors: a block is evaluated when any of its pixels lies in the mask.
  std::vector<unsigned char> anchors(mask.size(), 0);
  for (int y = 0; y < H; ++y)
  {
    for (int x = 0; x < W; ++x)
    {
      if (mask[static_cast<std::size_t>(y) * W + x])
      {
        anchors[static_cast<std::size_t>(y - y % step) * W + (x - x % step)] = 1;
      }
    }
  }
  OrientedGuidanceImages(flow, grid, anchors, bins, control, direction, singular);
  for (int y = 0; y < H; ++y)
  {
    for (int x = 0; x < W; ++x)
    {
      const std::size_t i = static_cast<std::size_t>(y) * W + x;
      const std::size_t a = static_cast<std::size_t>(y - y % step) * W + (x - x % step);
      control.Values[i] = control.Values[a];
      direction.Values[2 * i] = direction.Values[2 * a];
      direction.Values[2 * i + 1] = direction.Values[2 * a + 1];
    }
  }
}

// RGB of a (grey, RGB) pixel.
void ToRGB(const float* in, int channels, float* out)
{
  for (int k = 0; k < 3; ++k)
  {
    out[k] = in[channels >= 3 ? k : 0];
  }
}

// The section's pixels of region r from the patch method's source map (full-size pixels; a
// coarse level takes the full pixel at each of its pixels' centres).
void FillFromPatch(const PatchRegionResult& patch, const RegionTexture& t, int r, int f, int W,
                   int H, const SynthesisImage* control, IllustrationSection& section,
                   RegionSectionReport& report)
{
  const int w = section.Width;
  for (std::size_t i = 0; i < section.Region.size(); ++i)
  {
    if (section.Region[i] != r)
    {
      continue;
    }
    const int fx = std::min(static_cast<int>(i % w) * f + f / 2, W - 1);
    const int fy = std::min(static_cast<int>(i / w) * f + f / 2, H - 1);
    const std::size_t full = static_cast<std::size_t>(fy) * W + fx;
    const int ix = patch.SourceX[full], iy = patch.SourceY[full];
    if (ix < 0)
    {
      continue;
    }
    ++report.Pixels;
    ToRGB(t.Reference.Pixel(ix, iy), t.Reference.Channels, section.Colour.Values.data() + i * 3);
    section.SourceX[i] = ix;
    section.SourceY[i] = iy;
    if (control)
    {
      section.Control[i] = control->Values[full];
    }
    if (!section.Labels.Empty() && !t.LabelImage.Empty())
    {
      ToRGB(t.LabelImage.Pixel(ix, iy), t.LabelImage.Channels,
            section.Labels.Values.data() + i * 3);
    }
  }
}
}

SynthesisImage ResampleImage(const SynthesisImage& image, double scale)
{
  if (scale == 1.0)
  {
    return image;
  }
  const int w = std::max(1, static_cast<int>(std::lround(image.Width * scale)));
  const int h = std::max(1, static_cast<int>(std::lround(image.Height * scale)));
  SynthesisImage out(w, h, image.Channels);
  for (int y = 0; y < h; ++y)
  {
    const double sy = std::clamp((y + 0.5) / scale - 0.5, 0.0, image.Height - 1.0);
    const int y0 = static_cast<int>(sy), y1 = std::min(y0 + 1, image.Height - 1);
    const double fy = sy - y0;
    for (int x = 0; x < w; ++x)
    {
      const double sx = std::clamp((x + 0.5) / scale - 0.5, 0.0, image.Width - 1.0);
      const int x0 = static_cast<int>(sx), x1 = std::min(x0 + 1, image.Width - 1);
      const double fx = sx - x0;
      for (int c = 0; c < image.Channels; ++c)
      {
        const double top = (1 - fx) * image.Pixel(x0, y0)[c] + fx * image.Pixel(x1, y0)[c];
        const double bottom = (1 - fx) * image.Pixel(x0, y1)[c] + fx * image.Pixel(x1, y1)[c];
        out.Pixel(x, y)[c] = static_cast<float>((1 - fy) * top + fy * bottom);
      }
    }
  }
  return out;
}

PreparedIllustration::PreparedIllustration(const IllustrationModel& model,
                                           const IllustrationOptions& options)
  : Source(&model)
  , Settings(options)
{
  ExemplarOptions exemplarOptions;
  exemplarOptions.Levels = options.Levels;
  exemplarOptions.CoherenceK = options.CoherenceK;
  for (const IllustrationRegion& r : model.Regions)
  {
    Region prepared;
    const RegionTexture& t = r.Texture;
    const std::string what = "region '" + r.Name + "'";
    auto start = std::chrono::steady_clock::now();
    prepared.Scale = t.Scale;
    try
    {
      if (t.Type == TextureType::Layered)
      {
        LayeredReference reference = MakeLayeredReference(t, what, options.Guidance);
        prepared.OffsetX = reference.OffsetX;
        prepared.OffsetY = reference.OffsetY;
        const SynthesisImage colour = ResampleImage(WithoutAlpha(reference.Colour), t.Scale);
        const SynthesisImage control = ResampleImage(reference.Control, t.Scale);
        const std::vector<unsigned char> admissible =
          ResampleMask(reference.Admissible, reference.Colour.Width, reference.Colour.Height,
                       colour.Width, colour.Height, t.Scale);
        prepared.Exemplar =
          std::make_unique<TextureExemplar>(colour, exemplarOptions, &control, &admissible);
      }
      else
      {
        prepared.OffsetX = t.Rect[0];
        prepared.OffsetY = t.Rect[1];
        const SynthesisImage colour = ResampleImage(
          WithoutAlpha(Crop(t.Reference, t.Rect[0], t.Rect[1], t.Rect[2], t.Rect[3])), t.Scale);
        prepared.Exemplar = std::make_unique<TextureExemplar>(colour, exemplarOptions);
        if (t.Type == TextureType::Oriented)
        {
          // Section 4.4.3: the top face from the rectangle, the volume's slices by slant (one
          // exemplar, one control level per slant), the flow from the arrows.
          const std::size_t index = static_cast<std::size_t>(&r - model.Regions.data());
          const std::uint64_t seed = Mix(model.Digest ^ Mix(0x6f7269656e746564ULL + index));
          prepared.Slices = std::make_unique<OrientedReference>(
            MakeOrientedReference(*prepared.Exemplar, seed, options.Oriented));
          ExemplarOptions sliceOptions = exemplarOptions;
          sliceOptions.DepthLevels = prepared.Slices->Bins;
          prepared.SliceExemplar =
            std::make_unique<TextureExemplar>(prepared.Slices->Slices, sliceOptions,
                                              &prepared.Slices->Control,
                                              &prepared.Slices->Admissible);
          const auto b = model.Bounds();
          const double size = std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4] });
          prepared.Flow.emplace(t.Arrows, size, options.Oriented);
          if (prepared.Flow->Method() != "thin-plate 3D")
          {
            prepared.Note = "flow arrows do not span 3D: flow by " + prepared.Flow->Method();
          }
        }
      }
    }
    catch (const InputError& e)
    {
      const std::string message = e.what();
      throw InputError(message.rfind(what, 0) == 0 ? message : what + ": " + message);
    }
    prepared.AnalysisSeconds = SecondsSince(start);
    if (t.Type == TextureType::Layered)
    {
      start = std::chrono::steady_clock::now();
      prepared.Field =
        MakeDepthField(model, static_cast<int>(&r - model.Regions.data()), options.Guidance);
      prepared.FieldSeconds = SecondsSince(start);
    }
    this->Regions.push_back(std::move(prepared));
  }
}

std::uint64_t SectionSeed(const IllustrationModel& model, const Stroke& stroke, std::size_t region)
{
  const std::string text = FormatStroke(stroke);
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text)
  {
    h = (h ^ c) * 0x100000001b3ULL;
  }
  return Mix(model.Digest ^ Mix(h ^ Mix(region + 1)));
}

IllustrationSection SynthesizeSection(const PreparedIllustration& prepared, const SectionGrid& grid,
                                      const Stroke& stroke)
{
  const auto start = std::chrono::steady_clock::now();
  const IllustrationModel& model = prepared.Model();
  const IllustrationOptions& options = prepared.Options();
  const int W = grid.Width(), H = grid.Height();
  const std::size_t n = static_cast<std::size_t>(W) * H;
  const int level = options.Coarse ? options.Levels - 1 : 0;
  IllustrationSection section;
  section.Level = level;
  LevelSize(W, H, level, section.Width, section.Height);
  const int w = section.Width, h = section.Height;
  const std::size_t m = static_cast<std::size_t>(w) * h;
  section.Colour = SynthesisImage(w, h, 3);
  section.SourceX.assign(m, -1);
  section.SourceY.assign(m, -1);
  section.Control.assign(m, -1.0f);
  // The region of an output pixel: that of the full-size pixel at its centre.
  section.Region.assign(m, -1);
  const int f = 1 << level;
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const int fx = std::min(x * f + f / 2, W - 1), fy = std::min(y * f + f / 2, H - 1);
      section.Region[static_cast<std::size_t>(y) * w + x] =
        grid.Regions()[static_cast<std::size_t>(fy) * W + fx];
    }
  }
  bool labelled = false;
  for (const IllustrationRegion& r : model.Regions)
  {
    labelled = labelled || !r.Texture.LabelImage.Empty();
  }
  if (labelled)
  {
    section.Labels = SynthesisImage(w, h, 3);
  }
  const std::vector<std::size_t> fullPixels = grid.RegionPixels(model.Regions.size());
  std::size_t totalPixels = 0;
  for (std::size_t p : fullPixels)
  {
    totalPixels += p;
  }
  std::size_t donePixels = 0;
  for (std::size_t r = 0; r < model.Regions.size(); ++r)
  {
    const IllustrationRegion& region = model.Regions[r];
    const PreparedIllustration::Region& ready = prepared.At(r);
    RegionSectionReport report;
    report.Name = region.Name;
    report.Type = region.Texture.Type;
    report.Note = ready.Note;
    report.Seed = SectionSeed(model, stroke, r);
    const auto regionStart = std::chrono::steady_clock::now();
    std::vector<unsigned char> mask(n, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
      mask[i] = grid.Regions()[i] == static_cast<int>(r) ? 1 : 0;
    }
    if (fullPixels[r] == 0)
    {
      section.Reports.push_back(report);
      continue;
    }
    SynthesisImage control;
    if (ready.Field)
    {
      // The depth field on a lattice of every FieldStep-th pixel (clamped to the grid), then
      // bilinear in between; pixels of other regions get 0 (synthesis ignores them).
      const auto fieldStart = std::chrono::steady_clock::now();
      // The coarse preview samples it no finer than its own pixels.
      const int step = std::max({ 1, options.FieldStep, 1 << level });
      const int lw = (W - 1) / step + 2, lh = (H - 1) / step + 2;
      std::vector<double> lattice(static_cast<std::size_t>(lw) * lh, 0.0);
      std::vector<unsigned char> needed(lattice.size(), 0);
      for (int y = 0; y < H; ++y)
      {
        for (int x = 0; x < W; ++x)
        {
          if (mask[static_cast<std::size_t>(y) * W + x])
          {
            for (int b = 0; b < 2; ++b)
            {
              for (int a = 0; a < 2; ++a)
              {
                needed[static_cast<std::size_t>(y / step + b) * lw + x / step + a] = 1;
              }
            }
          }
        }
      }
      vtkSMPTools::For(0, lh, [&](int y0, int y1) {
        for (int ly = y0; ly < y1; ++ly)
        {
          for (int lx = 0; lx < lw; ++lx)
          {
            const std::size_t i = static_cast<std::size_t>(ly) * lw + lx;
            if (needed[i])
            {
              const Vec3 p = grid.PointAt(lx * step + 0.5, ly * step + 0.5);
              lattice[i] = ready.Field->Evaluate({ p[0], p[1], p[2] });
            }
          }
        }
      });
      control = SynthesisImage(W, H, 1);
      for (int y = 0; y < H; ++y)
      {
        for (int x = 0; x < W; ++x)
        {
          const std::size_t i = static_cast<std::size_t>(y) * W + x;
          if (!mask[i])
          {
            continue;
          }
          const int lx = x / step, ly = y / step;
          const double fx = static_cast<double>(x % step) / step;
          const double fy = static_cast<double>(y % step) / step;
          const double* row0 = lattice.data() + static_cast<std::size_t>(ly) * lw + lx;
          const double* row1 = row0 + lw;
          const double v = (1 - fy) * ((1 - fx) * row0[0] + fx * row0[1]) +
            fy * ((1 - fx) * row1[0] + fx * row1[1]);
          control.Values[i] = static_cast<float>(v);
        }
      }
      report.FieldSeconds = SecondsSince(fieldStart);
    }
    SynthesisImage direction;
    if (ready.Flow)
    {
      const auto guidanceStart = std::chrono::steady_clock::now();
      if (level == 0)
      {
        OrientedGuidanceImages(*ready.Flow, grid, mask, ready.Slices->Bins, control, direction,
                               report.SingularPixels);
      }
      else
      {
        CoarseOrientedGuidance(*ready.Flow, grid, mask, ready.Slices->Bins, 1 << level, control,
                               direction, report.SingularPixels);
      }
      report.GuidanceSeconds = SecondsSince(guidanceStart);
    }
    if (region.Texture.Method == TextureMethod::Patch)
    {
      // Appendix A's patch method (pvgIllustrationPatch.h): original reference pixels only.
      std::function<bool(double)> patchProgress;
      if (options.Progress)
      {
        const double base = static_cast<double>(donePixels) / std::max<std::size_t>(1, totalPixels);
        const double span =
          static_cast<double>(fullPixels[r]) / std::max<std::size_t>(1, totalPixels);
        patchProgress = [&options, base, span](double done) {
          return options.Progress(base + span * done);
        };
      }
      const PatchRegionResult patch =
        SynthesizePatchRegion(region.Texture, "region '" + region.Name + "'", mask, W, H,
                              ready.Field ? &control.Values : nullptr, report.Seed,
                              options.Guidance, patchProgress);
      donePixels += fullPixels[r];
      FillFromPatch(patch, region.Texture, static_cast<int>(r), f, W, H,
                    ready.Field ? &control : nullptr, section, report);
      report.Note = "patch method: " + std::to_string(patch.Patches) + " patches of " +
        std::to_string(patch.PatchSize) + " px, " + std::to_string(patch.DualCuts) + " of " +
        std::to_string(patch.Cuts) + " cuts by the dual path" +
        (patch.Unfilled ? ", " + std::to_string(patch.Unfilled) + " pixels unfilled" : "");
      report.Seconds = SecondsSince(regionStart);
      section.Reports.push_back(report);
      continue;
    }
    SynthesisOptions so;
    so.Width = W;
    so.Height = H;
    so.Seed = report.Seed;
    so.FinestLevel = level;
    so.Mask = &mask;
    so.TargetControl = (ready.Field || ready.Flow) ? &control : nullptr;
    so.TargetDirection = ready.Flow ? &direction : nullptr;
    so.OrderByControl = !ready.Flow;
    if (options.Progress)
    {
      const double base = static_cast<double>(donePixels) / std::max<std::size_t>(1, totalPixels);
      const double span =
        static_cast<double>(fullPixels[r]) / std::max<std::size_t>(1, totalPixels);
      so.Progress = [&options, base, span](double done) {
        return options.Progress(base + span * done);
      };
    }
    const TextureExemplar& exemplar = ready.Flow ? *ready.SliceExemplar : *ready.Exemplar;
    const SynthesisResult result = SynthesizeTexture(exemplar, so);
    if (result.Aborted)
    {
      throw Error("synthesis of region '" + region.Name + "' was stopped");
    }
    donePixels += fullPixels[r];
    const SynthesisLevel& out = result.Output;
    const ExemplarLevel& ex = exemplar.Level(level);
    const int rw = ex.Colour.Width;
    const int rw0 = ready.Exemplar->Level(0).Colour.Width;
    const RegionTexture& t = region.Texture;
    for (std::size_t i = 0; i < m; ++i)
    {
      if (section.Region[i] != static_cast<int>(r) || out.Source[i] < 0)
      {
        continue;
      }
      ++report.Pixels;
      ToRGB(out.Image.Values.data() + i * out.Image.Channels, out.Image.Channels,
            section.Colour.Values.data() + i * 3);
      // The exemplar pixel back to the reference image's pixel.
      const int s = out.Source[i];
      double ex0 = (s % rw) * f + 0.5 * f, ey0 = (s / rw) * f + 0.5 * f;
      if (ready.Slices)
      {
        // A slice pixel back to the rectangle's pixel its top-face pixel came from.
        const int sw = ready.Slices->Slices.Width, sh = ready.Slices->Slices.Height;
        const int sx = std::min(static_cast<int>(ex0), sw - 1);
        const int sy = std::min(static_cast<int>(ey0), sh - 1);
        const int rs = ready.Slices->Source[static_cast<std::size_t>(sy) * sw + sx];
        ex0 = rs % rw0 + 0.5;
        ey0 = rs / rw0 + 0.5;
      }
      const int ix =
        std::clamp(ready.OffsetX + static_cast<int>(ex0 / ready.Scale), 0, t.Reference.Width - 1);
      const int iy =
        std::clamp(ready.OffsetY + static_cast<int>(ey0 / ready.Scale), 0, t.Reference.Height - 1);
      section.SourceX[i] = ix;
      section.SourceY[i] = iy;
      if (ready.Field)
      {
        const int fx = std::min(static_cast<int>(i % w) * f + f / 2, W - 1);
        const int fy = std::min(static_cast<int>(i / w) * f + f / 2, H - 1);
        section.Control[i] = control.Values[static_cast<std::size_t>(fy) * W + fx];
      }
      if (labelled && !t.LabelImage.Empty())
      {
        ToRGB(t.LabelImage.Pixel(ix, iy), t.LabelImage.Channels,
              section.Labels.Values.data() + i * 3);
      }
    }
    report.LevelSeconds = result.LevelSeconds;
    report.ExhaustiveSearches = result.ExhaustiveSearches;
    report.Seconds = SecondsSince(regionStart);
    section.Reports.push_back(report);
  }
  section.Seconds = SecondsSince(start);
  return section;
}

IllustrationCut CutIllustration(const PreparedIllustration& prepared, const Stroke& stroke,
                                const std::string& strokeName)
{
  const IllustrationModel& model = prepared.Model();
  IllustrationCut cut;
  auto start = std::chrono::steady_clock::now();
  std::vector<const SolidMesh*> solids;
  for (const IllustrationRegion& r : model.Regions)
  {
    solids.push_back(&r.Solid);
  }
  const auto bounds = model.Bounds();
  StrokeSurfaceOptions surface;
  surface.Spacing = prepared.Options().Section.StrokeSpacing;
  cut.Cut = CutSolids(solids, SweptStrokeSurface(stroke, bounds.data(), surface), strokeName);
  cut.CutSeconds = SecondsSince(start);
  start = std::chrono::steady_clock::now();
  cut.Grid = std::make_unique<SectionGrid>(model, stroke, prepared.Options().Section);
  cut.GridSeconds = SecondsSince(start);
  cut.Section = SynthesizeSection(prepared, *cut.Grid, stroke);
  return cut;
}
}
