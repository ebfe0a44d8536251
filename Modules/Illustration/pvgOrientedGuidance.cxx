// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgOrientedGuidance.h"

#include "pvgError.h"
#include "pvgTextureSynthesis.h"

#include <algorithm>
#include <cmath>

namespace pvg
{
namespace
{
std::uint64_t Mix(std::uint64_t x) // splitmix64's finaliser
{
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

double Unit(std::uint64_t h) // [0, 1)
{
  return static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0);
}
}

FlowField::FlowField(const std::vector<FlowArrow>& arrows, double modelSize,
                     const OrientedOptions& options)
  : Cell(options.RandomCell * modelSize)
  , Singular(options.Singular)
{
  if (arrows.empty())
  {
    throw InputError("an oriented texture needs at least one flow arrow");
  }
  // At most MaximumFlowArrows, spread evenly (farthest-point sampling), as the depth field's
  // constraints are: the dense solve is cubic in their number.
  std::vector<Vec3> positions;
  for (const FlowArrow& a : arrows)
  {
    positions.push_back(a.At);
  }
  for (std::size_t i : FarthestPointSubset(positions, MaximumFlowArrows))
  {
    FlowArrow a = arrows[i];
    a.Direction = Normalized(a.Direction);
    this->Arrows.push_back(a);
  }
  const std::size_t n = this->Arrows.size();
  if (n == 1)
  {
    this->Kind = "constant";
    return;
  }
  std::vector<double> values[3];
  for (const FlowArrow& a : this->Arrows)
  {
    for (int k = 0; k < 3; ++k)
    {
      values[k].push_back(a.Direction[k]);
    }
  }
  // Turk & O'Brien in 3D when the arrows span space (ThinPlate refuses coplanar points).
  try
  {
    std::vector<ThinPlate3::Point> centres;
    for (const FlowArrow& a : this->Arrows)
    {
      centres.push_back({ a.At[0], a.At[1], a.At[2] });
    }
    for (int k = 0; k < 3; ++k)
    {
      this->Volume[k].emplace(centres, values[k]);
    }
    this->Kind = "thin-plate 3D";
    return;
  }
  catch (const InputError&)
  {
    for (auto& v : this->Volume)
    {
      v.reset();
    }
  }
  // The plane of the arrows: through the first, spanned by the direction to the farthest one
  // and, of the rest, the one farthest from that line.
  this->PlaneOrigin = this->Arrows[0].At;
  std::size_t far = 0;
  double best = 0.0;
  for (std::size_t i = 1; i < n; ++i)
  {
    const double d = Norm(Sub(this->Arrows[i].At, this->PlaneOrigin));
    if (d > best)
    {
      best = d;
      far = i;
    }
  }
  if (best > 0.0)
  {
    this->PlaneU = Normalized(Sub(this->Arrows[far].At, this->PlaneOrigin));
    double across = 0.0;
    for (std::size_t i = 1; i < n; ++i)
    {
      const Vec3 d = Sub(this->Arrows[i].At, this->PlaneOrigin);
      const Vec3 off = Sub(d, Scale(this->PlaneU, Dot(d, this->PlaneU)));
      if (Norm(off) > across)
      {
        across = Norm(off);
        this->PlaneV = Normalized(off);
      }
    }
    if (n >= 3 && across > 1e-9 * best)
    {
      try
      {
        std::vector<ThinPlate2::Point> centres;
        for (const FlowArrow& a : this->Arrows)
        {
          const Vec3 d = Sub(a.At, this->PlaneOrigin);
          centres.push_back({ Dot(d, this->PlaneU), Dot(d, this->PlaneV) });
        }
        for (int k = 0; k < 3; ++k)
        {
          this->Plane[k].emplace(centres, values[k]);
        }
        this->Kind = "thin-plate 2D (coplanar arrows)";
        return;
      }
      catch (const InputError&)
      {
        for (auto& v : this->Plane)
        {
          v.reset();
        }
      }
    }
  }
  this->Kind = "inverse distance";
}

Vec3 FlowField::Interpolate(const Vec3& p) const
{
  if (this->Volume[0])
  {
    return { this->Volume[0]->Evaluate({ p[0], p[1], p[2] }),
             this->Volume[1]->Evaluate({ p[0], p[1], p[2] }),
             this->Volume[2]->Evaluate({ p[0], p[1], p[2] }) };
  }
  if (this->Plane[0])
  {
    const Vec3 d = Sub(p, this->PlaneOrigin);
    const ThinPlate2::Point q{ Dot(d, this->PlaneU), Dot(d, this->PlaneV) };
    return { this->Plane[0]->Evaluate(q), this->Plane[1]->Evaluate(q),
             this->Plane[2]->Evaluate(q) };
  }
  if (this->Arrows.size() == 1)
  {
    return this->Arrows[0].Direction;
  }
  // Shepard: weights 1 / d^2, exact at an arrow.
  Vec3 sum{ 0, 0, 0 };
  double weights = 0.0;
  for (const FlowArrow& a : this->Arrows)
  {
    const Vec3 d = Sub(p, a.At);
    const double d2 = Dot(d, d);
    if (d2 == 0.0)
    {
      return a.Direction;
    }
    const double w = 1.0 / d2;
    sum = { sum[0] + w * a.Direction[0], sum[1] + w * a.Direction[1],
            sum[2] + w * a.Direction[2] };
    weights += w;
  }
  return Scale(sum, 1.0 / weights);
}

Vec3 FlowField::Evaluate(const Vec3& p, bool* singular) const
{
  const Vec3 f = this->Interpolate(p);
  const double length = Norm(f);
  if (singular)
  {
    *singular = !(length >= this->Singular);
  }
  if (length >= this->Singular)
  {
    return Scale(f, 1.0 / length);
  }
  // A pseudo-random unit vector keyed to the cell of p (uniform on the sphere).
  std::uint64_t h = 0x51ed270b27a5f3c1ULL;
  for (int k = 0; k < 3; ++k)
  {
    const auto cell = static_cast<std::int64_t>(std::floor(p[k] / this->Cell));
    h = Mix(h ^ static_cast<std::uint64_t>(cell));
  }
  const double z = 2.0 * Unit(h) - 1.0, phi = 2.0 * M_PI * Unit(Mix(h));
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return { r * std::cos(phi), r * std::sin(phi), z };
}

int SlantBin(double slant, int steps)
{
  const double step = 0.5 * M_PI / steps;
  return std::clamp(static_cast<int>(std::lround(slant / step)), 0, steps);
}

OrientedReference MakeOrientedReference(const TextureExemplar& rectangle, std::uint64_t seed,
                                        const OrientedOptions& options)
{
  const int V = options.VolumeSize, S = options.SliceSize, pad = options.Padding;
  if (V < 16 || S < 12 || S > V || options.SlantSteps < 1 || options.SlantSteps > 256 ||
      pad < 0 || pad > 16)
  {
    throw InputError("the oriented reference needs a volume of at least 16, slices of 12 to its "
                     "side and 1 to 256 slant steps");
  }
  OrientedReference ref;
  SynthesisOptions so;
  so.Width = V;
  so.Height = V;
  so.Seed = seed;
  const SynthesisResult top = SynthesizeTexture(rectangle, so);
  ref.Top = top.Output.Image;
  ref.TopSource = top.Output.Source;
  const int channels = ref.Top.Channels;
  ref.Bins = options.SlantSteps + 1;
  ref.SliceStride = S + 2 * pad;
  const int W = ref.Bins * ref.SliceStride, H = S + 2 * pad;
  ref.Slices = SynthesisImage(W, H, channels);
  ref.Control = SynthesisImage(W, H, 1);
  ref.Admissible.assign(static_cast<std::size_t>(W) * H, 0);
  ref.Source.assign(static_cast<std::size_t>(W) * H, 0);
  const double c = V / 2, half = (S - 1) / 2; // integers: slant 0 samples pixels exactly
  for (int b = 0; b < ref.Bins; ++b)
  {
    const double cosine = std::cos(b * 0.5 * M_PI / options.SlantSteps);
    const float control = static_cast<float>((b + 0.5) / ref.Bins);
    for (int y = 0; y < H; ++y)
    {
      for (int x = 0; x < ref.SliceStride; ++x)
      {
        // Padding repeats the slice's edge pixels (the clamped border of a lone image).
        const int i = std::clamp(x - pad, 0, S - 1), j = std::clamp(y - pad, 0, S - 1);
        const double tx = std::clamp(c + (j - half), 0.0, V - 1.0);
        const double ty = std::clamp(c + (i - half) * cosine, 0.0, V - 1.0);
        const int x0 = static_cast<int>(tx), y0 = static_cast<int>(ty);
        const int x1 = std::min(x0 + 1, V - 1), y1 = std::min(y0 + 1, V - 1);
        const double fx = tx - x0, fy = ty - y0;
        const int sx = b * ref.SliceStride + x;
        float* out = ref.Slices.Pixel(sx, y);
        for (int k = 0; k < channels; ++k)
        {
          const double t0 = (1 - fx) * ref.Top.Pixel(x0, y0)[k] + fx * ref.Top.Pixel(x1, y0)[k];
          const double t1 = (1 - fx) * ref.Top.Pixel(x0, y1)[k] + fx * ref.Top.Pixel(x1, y1)[k];
          out[k] = static_cast<float>((1 - fy) * t0 + fy * t1);
        }
        const std::size_t s = static_cast<std::size_t>(y) * W + sx;
        ref.Control.Values[s] = control;
        ref.Admissible[s] = x >= pad && x < pad + S && y >= pad && y < pad + S;
        const int nx = static_cast<int>(std::lround(tx)), ny = static_cast<int>(std::lround(ty));
        ref.Source[s] = ref.TopSource[static_cast<std::size_t>(ny) * V + nx];
      }
    }
  }
  return ref;
}

OrientedTarget OrientedTargetAt(const FlowField& flow, const Vec3& p, const Vec3& ex,
                                const Vec3& ey, int steps)
{
  OrientedTarget t;
  const Vec3 f = flow.Evaluate(p, &t.Singular);
  const Vec3 normal = Normalized(Cross(ex, ey));
  const double slant = std::acos(std::clamp(std::abs(Dot(normal, f)), 0.0, 1.0));
  t.Bin = SlantBin(slant, steps);
  const double dx = Dot(f, ex), dy = Dot(f, ey);
  const double length = std::hypot(dx, dy);
  if (length > 1e-9)
  {
    t.DirectionX = static_cast<float>(dx / length);
    t.DirectionY = static_cast<float>(dy / length);
    const float n = std::hypot(t.DirectionX, t.DirectionY); // unit in float as well
    t.DirectionX /= n;
    t.DirectionY /= n;
  }
  return t;
}
}
