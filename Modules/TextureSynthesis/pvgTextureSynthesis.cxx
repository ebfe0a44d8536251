// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgTextureSynthesis.h"

#include "pvgError.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

namespace pvg
{
namespace
{
struct Offset
{
  int A, B; // along the frame's first axis (x, or the control gradient), along its second
};

// Wei & Levoy's neighbourhoods, in the frame of the pixel (identity for isotropic synthesis).
std::vector<Offset> SquareOffsets(int ra, int rb, bool withCentre)
{
  std::vector<Offset> offsets;
  for (int b = -rb; b <= rb; ++b)
  {
    for (int a = -ra; a <= ra; ++a)
    {
      if (withCentre || a != 0 || b != 0)
      {
        offsets.push_back({ a, b });
      }
    }
  }
  return offsets;
}

std::vector<Offset> CausalOffsets() // the 5x5 L shape: two rows above, two pixels to the left
{
  std::vector<Offset> offsets;
  for (int b = -2; b <= 0; ++b)
  {
    for (int a = -2; a <= 2; ++a)
    {
      if (b < 0 || a < 0)
      {
        offsets.push_back({ a, b });
      }
    }
  }
  return offsets;
}

std::uint64_t Mix(std::uint64_t x) // splitmix64's finaliser
{
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// A frame per pixel: its first axis (gx, gy), its second (-gy, gx).
struct Frames
{
  std::vector<float> X, Y; // empty: identity frames
  void Shift(std::size_t i, const Offset& o, int& dx, int& dy) const
  {
    if (this->X.empty())
    {
      dx = o.A;
      dy = o.B;
      return;
    }
    const float gx = this->X[i], gy = this->Y[i];
    dx = static_cast<int>(std::lround(o.A * gx - o.B * gy));
    dy = static_cast<int>(std::lround(o.A * gy + o.B * gx));
  }
};

Frames TargetFrames(const SynthesisImage& control)
{
  Frames f;
  f.X.assign(control.PixelCount(), 1.0f);
  f.Y.assign(control.PixelCount(), 0.0f);
  for (int y = 0; y < control.Height; ++y)
  {
    for (int x = 0; x < control.Width; ++x)
    {
      const std::size_t i = static_cast<std::size_t>(y) * control.Width + x;
      const float gx = 0.5f * (control.Clamped(x + 1, y)[0] - control.Clamped(x - 1, y)[0]);
      const float gy = 0.5f * (control.Clamped(x, y + 1)[0] - control.Clamped(x, y - 1)[0]);
      const float n = std::sqrt(gx * gx + gy * gy);
      if (n > 1e-9f)
      {
        f.X[i] = gx / n;
        f.Y[i] = gy / n;
      }
    }
  }
  return f;
}

// Everything one level's search needs.
struct LevelSearch
{
  const ExemplarLevel* Ref = nullptr;
  const ExemplarLevel* RefParent = nullptr; // null at the coarsest level
  Frames RefFrames, RefParentFrames;
  std::vector<Offset> Current, Parent;
  int Channels = 0;
  int Dims = 0;
  std::vector<float> Features; // per reference pixel: current then parent neighbourhood

  void Prepare()
  {
    const SynthesisImage& ref = this->Ref->Colour;
    this->Channels = ref.Channels;
    this->Dims = static_cast<int>(this->Current.size() + this->Parent.size()) * this->Channels;
    this->Features.assign(ref.PixelCount() * this->Dims, 0.0f);
    vtkSMPTools::For(0, ref.Height, [&](int y0, int y1) {
      for (int y = y0; y < y1; ++y)
      {
        for (int x = 0; x < ref.Width; ++x)
        {
          const std::size_t i = static_cast<std::size_t>(y) * ref.Width + x;
          float* out = this->Features.data() + i * this->Dims;
          for (const Offset& o : this->Current)
          {
            int dx, dy;
            this->RefFrames.Shift(i, o, dx, dy);
            const float* p = ref.Clamped(x + dx, y + dy);
            out = std::copy(p, p + this->Channels, out);
          }
          if (this->RefParent)
          {
            const SynthesisImage& parent = this->RefParent->Colour;
            for (const Offset& o : this->Parent)
            {
              int dx, dy;
              this->RefFrames.Shift(i, o, dx, dy);
              const float* p = parent.Clamped(x / 2 + dx, y / 2 + dy);
              out = std::copy(p, p + this->Channels, out);
            }
          }
        }
      }
    });
  }
};

class LevelSynthesizer
{
public:
  LevelSynthesizer(const TextureExemplar& exemplar, const SynthesisOptions& options,
                   SynthesisResult& result)
    : Exemplar(exemplar)
    , Options(options)
    , Result(result)
  {
  }

  // Synthesizes level `l`; `parent` is level l+1 (null at the coarsest).
  bool Run(int l, int width, int height, const std::vector<unsigned char>& mask,
           const SynthesisImage* control, const SynthesisImage* direction,
           const SynthesisLevel* parent, SynthesisLevel& out, double progressBase,
           double progressSpan)
  {
    const bool coarsest = parent == nullptr;
    const bool layered = control != nullptr;
    LevelSearch search;
    search.Ref = &this->Exemplar.Level(l);
    search.RefParent = coarsest ? nullptr : &this->Exemplar.Level(l + 1);
    if (layered && !direction)
    {
      search.RefFrames.X = search.Ref->GradientX;
      search.RefFrames.Y = search.Ref->GradientY;
      search.Current = coarsest ? SquareOffsets(1, 1, false) : SquareOffsets(1, 2, false);
    }
    else
    {
      search.Current = coarsest ? SquareOffsets(1, 1, false) : CausalOffsets();
    }
    if (!coarsest)
    {
      search.Parent = SquareOffsets(1, 1, true);
    }
    search.Prepare();
    const SynthesisImage& ref = search.Ref->Colour;
    const int rw = ref.Width, rh = ref.Height;
    const int channels = ref.Channels;
    const int levels = this->Exemplar.Options().DepthLevels;

    Frames frames;
    std::vector<int> depth;
    if (direction)
    {
      frames.X.resize(direction->PixelCount());
      frames.Y.resize(direction->PixelCount());
      for (std::size_t i = 0; i < frames.X.size(); ++i)
      {
        frames.X[i] = direction->Values[2 * i];
        frames.Y[i] = direction->Values[2 * i + 1];
      }
    }
    else if (layered)
    {
      frames = TargetFrames(*control);
    }
    if (layered)
    {
      depth.resize(control->PixelCount());
      for (std::size_t i = 0; i < depth.size(); ++i)
      {
        depth[i] = this->NonEmptyBucket(*search.Ref, DepthLevelOf(control->Values[i], levels));
      }
    }

    out.Level = l;
    out.Image = SynthesisImage(width, height, channels);
    out.Source.assign(static_cast<std::size_t>(width) * height, -1);
    std::vector<unsigned char> done(out.Source.size(), 0);
    const std::uint64_t seed = Mix(this->Options.Seed ^ Mix(static_cast<std::uint64_t>(l) + 1));
    const auto assign = [&](std::size_t i, int s) {
      out.Source[i] = s;
      const float* c = ref.Values.data() + static_cast<std::size_t>(s) * channels;
      std::copy(c, c + channels, out.Image.Values.data() + i * channels);
    };
    if (coarsest) // Wei & Levoy: start from noise drawn from the exemplar
    {
      for (std::size_t i = 0; i < out.Source.size(); ++i)
      {
        if (!mask[i])
        {
          continue;
        }
        const std::uint64_t r = Mix(seed ^ (static_cast<std::uint64_t>(i) * 0x632be59bd9b4e019ULL));
        if (layered)
        {
          const std::vector<int>& bucket = search.Ref->Buckets[depth[i]];
          assign(i, bucket[r % bucket.size()]);
        }
        else
        {
          assign(i, static_cast<int>(r % static_cast<std::uint64_t>(rw * rh)));
        }
        done[i] = 1;
      }
    }

    // Synthesis order: scanline, or by target depth for layered textures.
    std::vector<int> order;
    for (std::size_t i = 0; i < out.Source.size(); ++i)
    {
      if (mask[i])
      {
        order.push_back(static_cast<int>(i));
      }
    }
    if (layered && this->Options.OrderByControl)
    {
      std::stable_sort(order.begin(), order.end(),
                       [control](int a, int b) { return control->Values[a] < control->Values[b]; });
    }

    const int dims = search.Dims;
    std::vector<float> target(dims), weight(dims);
    std::vector<int> stamp(static_cast<std::size_t>(rw) * rh, -1);
    std::vector<int> candidates;
    const int passes = coarsest ? std::max(1, this->Options.CoarsePasses) : 1;
    const std::size_t total = order.size() * passes;
    std::size_t visited = 0;
    int stampId = 0;
    const int k = search.Ref->K;
    for (int pass = 0; pass < passes; ++pass)
    {
      for (int i : order)
      {
        if ((++visited & 4095) == 0 && this->Options.Progress &&
            !this->Options.Progress(progressBase +
                                    progressSpan * static_cast<double>(visited) / total))
        {
          return false;
        }
        const int x = i % width, y = i / width;
        // The target neighbourhood and which of its pixels are known.
        int component = 0;
        candidates.clear();
        ++stampId;
        const auto offer = [&](int cx, int cy) {
          if (cx < 0 || cy < 0 || cx >= rw || cy >= rh)
          {
            return;
          }
          const int c = cy * rw + cx;
          for (int j = -1; j < k; ++j)
          {
            const int s = j < 0 ? c : search.Ref->Similar[static_cast<std::size_t>(c) * k + j];
            if (s < 0 || stamp[s] == stampId)
            {
              continue;
            }
            stamp[s] = stampId;
            if (!layered || search.Ref->Depth[s] == depth[i])
            {
              candidates.push_back(s);
            }
          }
        };
        for (const Offset& o : search.Current)
        {
          int dx, dy;
          frames.Shift(static_cast<std::size_t>(i), o, dx, dy);
          const int qx = x + dx, qy = y + dy;
          const bool known = qx >= 0 && qy >= 0 && qx < width && qy < height &&
            done[static_cast<std::size_t>(qy) * width + qx];
          const float value = known ? 1.0f : 0.0f;
          if (known)
          {
            const std::size_t q = static_cast<std::size_t>(qy) * width + qx;
            const float* c = out.Image.Values.data() + q * channels;
            std::copy(c, c + channels, target.data() + component);
            // Coherent candidate: the source of q, shifted back by the offset in the reference
            // frame.
            const int s = out.Source[q];
            int rx, ry;
            search.RefFrames.Shift(static_cast<std::size_t>(s), o, rx, ry);
            offer(s % rw - rx, s / rw - ry);
          }
          std::fill(weight.begin() + component, weight.begin() + component + channels, value);
          component += channels;
        }
        if (parent)
        {
          const int pw = parent->Image.Width, ph = parent->Image.Height;
          for (const Offset& o : search.Parent)
          {
            int dx, dy;
            frames.Shift(static_cast<std::size_t>(i), o, dx, dy);
            const int px = std::clamp(x / 2 + dx, 0, pw - 1),
                      py = std::clamp(y / 2 + dy, 0, ph - 1);
            const std::size_t q = static_cast<std::size_t>(py) * pw + px;
            const bool known = parent->Source[q] >= 0;
            if (known)
            {
              const float* c = parent->Image.Values.data() + q * channels;
              std::copy(c, c + channels, target.data() + component);
            }
            std::fill(weight.begin() + component, weight.begin() + component + channels,
                      known ? 1.0f : 0.0f);
            component += channels;
          }
          // The child of the coarser pixel's source (multi-resolution coherence).
          const int ps = parent->Source[static_cast<std::size_t>(y / 2) * pw + x / 2];
          if (ps >= 0)
          {
            const int prw = search.RefParent->Colour.Width;
            offer(std::min(2 * (ps % prw) + x % 2, rw - 1),
                  std::min(2 * (ps / prw) + y % 2, rh - 1));
          }
        }
        if (coarsest && out.Source[i] >= 0)
        {
          offer(out.Source[i] % rw,
                out.Source[i] / rw); // the current (noise or earlier pass) source
        }
        if (candidates.empty()) // nothing admissible: exhaustive search
        {
          ++this->Result.ExhaustiveSearches;
          if (layered)
          {
            candidates = search.Ref->Buckets[depth[i]];
          }
          else
          {
            candidates.resize(static_cast<std::size_t>(rw) * rh);
            std::iota(candidates.begin(), candidates.end(), 0);
          }
        }
        int best = -1;
        float bestDistance = std::numeric_limits<float>::infinity();
        for (int s : candidates)
        {
          const float* f = search.Features.data() + static_cast<std::size_t>(s) * dims;
          // Eight independent partial sums (a fixed order, so still deterministic) let the
          // compiler vectorise what one running sum would serialise.
          float part[8] = { 0, 0, 0, 0, 0, 0, 0, 0 };
          int j = 0;
          for (; j + 8 <= dims; j += 8)
          {
            for (int u = 0; u < 8; ++u)
            {
              const float t = target[j + u] - f[j + u];
              part[u] += weight[j + u] * t * t;
            }
          }
          for (; j < dims; ++j)
          {
            const float t = target[j] - f[j];
            part[0] += weight[j] * t * t;
          }
          const float d = ((part[0] + part[1]) + (part[2] + part[3])) +
            ((part[4] + part[5]) + (part[6] + part[7]));
          if (d < bestDistance || (d == bestDistance && s < best))
          {
            bestDistance = d;
            best = s;
          }
        }
        this->Result.CandidatesEvaluated += candidates.size();
        assign(static_cast<std::size_t>(i), best);
        done[i] = 1;
      }
    }
    return true;
  }

private:
  // The depth level itself when reference pixels have it, else the nearest level that has some.
  int NonEmptyBucket(const ExemplarLevel& ref, int level) const
  {
    const int n = static_cast<int>(ref.Buckets.size());
    for (int d = 0; d < n; ++d)
    {
      if (level - d >= 0 && !ref.Buckets[level - d].empty())
      {
        return level - d;
      }
      if (level + d < n && !ref.Buckets[level + d].empty())
      {
        return level + d;
      }
    }
    return level;
  }

  const TextureExemplar& Exemplar;
  const SynthesisOptions& Options;
  SynthesisResult& Result;
};
}

void LevelSize(int width, int height, int level, int& levelWidth, int& levelHeight)
{
  levelWidth = width;
  levelHeight = height;
  for (int l = 0; l < level; ++l)
  {
    levelWidth = (levelWidth + 1) / 2;
    levelHeight = (levelHeight + 1) / 2;
  }
}

SynthesisResult SynthesizeTexture(const TextureExemplar& exemplar, const SynthesisOptions& options)
{
  const int w = options.Width, h = options.Height;
  if (w < 1 || h < 1 || w > 16384 || h > 16384)
  {
    throw InputError("the output size must be 1 to 16384 pixels each way, not " +
                     std::to_string(w) + "x" + std::to_string(h));
  }
  const int levels = exemplar.Levels();
  if (options.FinestLevel < 0 || options.FinestLevel >= levels)
  {
    throw InputError("the finest level to synthesize must lie in 0.." + std::to_string(levels - 1));
  }
  const std::size_t n = static_cast<std::size_t>(w) * h;
  if (options.Mask && options.Mask->size() != n)
  {
    throw InputError("the mask must have the output's size (" + std::to_string(w) + "x" +
                     std::to_string(h) + ")");
  }
  std::vector<SynthesisImage> controls;
  if (options.TargetControl)
  {
    const SynthesisImage& t = *options.TargetControl;
    if (!exemplar.Layered())
    {
      throw InputError("a target control map needs a reference control map (layered synthesis)");
    }
    if (t.Width != w || t.Height != h || t.Channels != 1 || t.Values.size() != n)
    {
      throw InputError("the target control map must be one channel of the output's size (" +
                       std::to_string(w) + "x" + std::to_string(h) + ")");
    }
    for (float v : t.Values)
    {
      if (!std::isfinite(v))
      {
        throw InputError("the target control map has non-finite values");
      }
    }
    controls = GaussianPyramid(t, levels);
  }
  // The target direction per level: that of the finest pixel a level's pixel is centred on
  // (Downsample centres pixel (i, j) on pixel (2i, 2j) of the level below). Directions are
  // orientations of fibres, so they are sampled, not averaged (opposite vectors would cancel).
  std::vector<SynthesisImage> directions;
  if (options.TargetDirection)
  {
    const SynthesisImage& d = *options.TargetDirection;
    if (d.Width != w || d.Height != h || d.Channels != 2 || d.Values.size() != 2 * n)
    {
      throw InputError("the target direction must be two channels of the output's size (" +
                       std::to_string(w) + "x" + std::to_string(h) + ")");
    }
    for (std::size_t i = 0; i < n; ++i)
    {
      const float x = d.Values[2 * i], y = d.Values[2 * i + 1];
      if (!std::isfinite(x) || !std::isfinite(y) || std::abs(x * x + y * y - 1.0f) > 1e-3f)
      {
        throw InputError("the target direction must hold finite unit vectors");
      }
    }
    for (int l = 0; l < levels; ++l)
    {
      int lw, lh;
      LevelSize(w, h, l, lw, lh);
      SynthesisImage level(lw, lh, 2);
      for (int y = 0; y < lh; ++y)
      {
        for (int x = 0; x < lw; ++x)
        {
          const float* v = d.Pixel(std::min(x << l, w - 1), std::min(y << l, h - 1));
          level.Pixel(x, y)[0] = v[0];
          level.Pixel(x, y)[1] = v[1];
        }
      }
      directions.push_back(std::move(level));
    }
  }
  std::vector<std::vector<unsigned char>> masks(levels);
  masks[0] = options.Mask ? *options.Mask : std::vector<unsigned char>(n, 1);
  for (int l = 1; l < levels; ++l)
  {
    int pw, ph;
    LevelSize(w, h, l - 1, pw, ph);
    masks[l] = DownsampleMask(masks[l - 1], pw, ph);
  }

  SynthesisResult result;
  result.LevelSeconds.assign(levels, 0.0);
  LevelSynthesizer synthesizer(exemplar, options, result);
  // Work per level is proportional to its pixels: progress fractions weighted so.
  double totalWork = 0.0;
  for (int l = options.FinestLevel; l < levels; ++l)
  {
    totalWork += std::ldexp(1.0, -2 * l);
  }
  double base = 0.0;
  SynthesisLevel previous;
  for (int l = levels - 1; l >= options.FinestLevel; --l)
  {
    const auto start = std::chrono::steady_clock::now();
    int lw, lh;
    LevelSize(w, h, l, lw, lh);
    SynthesisLevel level;
    const double span = std::ldexp(1.0, -2 * l) / totalWork;
    const bool finished =
      synthesizer.Run(l, lw, lh, masks[l], controls.empty() ? nullptr : &controls[l],
                      directions.empty() ? nullptr : &directions[l],
                      l == levels - 1 ? nullptr : &previous, level, base, span);
    base += span;
    level.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    result.LevelSeconds[l] = level.Seconds;
    if (!finished)
    {
      result.Aborted = true;
      result.Output = std::move(previous);
      return result;
    }
    if (options.LevelDone && !options.LevelDone(level) && l > options.FinestLevel)
    {
      result.Aborted = true;
      result.Output = std::move(level);
      return result;
    }
    previous = std::move(level);
  }
  result.Output = std::move(previous);
  return result;
}
}
