// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgKnifePath.h
 * @brief The path of the knife's blade: normal mode (straight) and skin peel (along the
 * surface), the finishing rule on release, and the cutting surface the blade sweeps.
 *
 * Owada, "Practical Volume Graphics", section 7.2 ("Moving a knife", figures 7.8 and 7.9) and
 * 7.2.1 ("Computing the knife motion path in skin peel mode", figure 7.12). The blade is the
 * line through the knife's origin along its x axis; it moves in the knife's y-z plane, so its
 * path is a curve in knife coordinates (y, z) and the cut is that curve swept along x. When the
 * knife is put, the model is rendered along x (pvg::KnifeImage). In the column of the knife,
 * the bounds of the foreground run that holds the blade are found, and the nearer one gives
 * r, the blade's depth under the surface (step 3). If r is zero or larger than
 * KnifePathOptions::PeelFraction times the foreground's extent along z, the mode is normal and
 * the blade goes straight along y. Otherwise (skin peel) the foreground is eroded by a disc of
 * radius r (step 4: the points whose exact distance to the background is at least r); the
 * blade goes straight until it touches the eroded outline and then follows it (7.12(g)): each
 * step of half a pixel is projected back onto the outline (Newton's method on the
 * interpolated distance field). On release, straight ahead is tried: if the blade leaves the
 * model within 4r that is the end; otherwise an arc of radius r turning towards the outline is
 * added, then a straight line along its end (section 7.2.1, last paragraph), so that the cut
 * splits the model and stays smooth. Normal mode finishes straight ahead.
 *
 * The cutting surface is the finished path, extended backwards from its start and forwards
 * from its end past the model, swept along x past the model's extent. Its triangles face
 * X × t (t the path's direction): the side a piece gets from pvg::CutSolids is +1 on that side.
 * In skin peel the peeled layer lies on the side of the nearer bound: PeelSide().
 */
#ifndef pvgKnifePath_h
#define pvgKnifePath_h

#include "PVGKnifeModule.h"
#include "pvgKnifeDepthImage.h"
#include "pvgKnifeFrame.h"
#include "pvgStrokeGeometry.h" // pvg::Polyline2

#include <string>

namespace pvg
{
enum class KnifeMode
{
  Normal,
  SkinPeel
};

PVGKNIFE_EXPORT const char* KnifeModeName(KnifeMode mode); ///< "normal", "skin-peel"

struct KnifePathOptions
{
  KnifeImageOptions Image;
  /// Skin peel only while r <= PeelFraction times the foreground's height (along the knife's
  /// z) in the knife's column: a peel takes less than a sixth of what lies under the blade.
  double PeelFraction = 1.0 / 6.0;
  /// Length of one step of the contour follower, in pixels of the knife image.
  double StepPixels = 0.5;
  /// Straight ahead on release is adopted if the blade leaves the model within this many r.
  double FinishReach = 4.0;
  /// Spacing of the path's points in the cutting surface, in pixels of the knife image.
  double SurfacePixels = 4.0;
  /// Segments of the cutting surface along x. Fewer, larger triangles mean fewer intersections
  /// to corefine; smaller ones have tighter boxes, so that fewer of the model's triangles enter
  /// the corefined band when x runs oblique to the world's axes. Measured on the 100k-triangle
  /// sphere (benchmarks.md, "Knife"): 4 is within 10 % of the best of 1, 2, 4, 8 for a normal
  /// cut, a skin peel and an oblique knife alike.
  int XSegments = 4;
};

class PVGKNIFE_EXPORT KnifePath
{
public:
  /// Renders `model` along the frame's x and decides the mode and r (when the knife is put).
  KnifePath(const IndexedMesh& model, const KnifeFrame& frame,
            const KnifePathOptions& options = KnifePathOptions());

  KnifeMode Mode() const { return this->PathMode; }
  /// The blade's depth under the nearer bound (world units); 0 when it is not inside.
  double Radius() const { return this->R; }
  /// +1 when the nearer bound lies towards the knife's +z (the peel on the cut's +1 side).
  int PeelSide() const { return this->Side; }
  const KnifeFrame& Frame() const { return this->KnifeFrameValue; }
  const KnifeImage& Image() const { return this->Picture; }

  /// Moves the blade on until it has travelled `distance` (world units) from the start; a
  /// shorter distance than travelled already changes nothing (the cut made stays).
  void AdvanceTo(double distance);
  double Travelled() const { return this->Length; }
  /// The blade's path so far in knife coordinates (y, z), from (0, 0).
  const Polyline2& Traced() const { return this->Points; }
  /// The blade's direction of motion now (unit, knife y-z).
  Point2 Direction() const { return this->Heading; }

  /**
   * The path on release: what was traced plus the finishing rule (straight ahead if the
   * blade leaves the model within FinishReach * r, else an arc of radius r and a straight
   * line), ending where the blade has left the model's image. `straight` tells which.
   */
  Polyline2 Finished(bool* straight = nullptr) const;

  /**
   * The cutting surface of a path (knife coordinates): extended backwards along its first
   * direction and forwards along its last past the knife image, resampled every
   * SurfacePixels, swept along x over the model's extent plus a margin. Throws
   * pvg::InputError when the extended path crosses itself. `swept` receives the extended,
   * resampled path the surface was swept along.
   */
  IndexedMesh CuttingSurface(const Polyline2& path, Polyline2* swept = nullptr) const;

  /// Arc length of a polyline and the point at distance `s` along it.
  static Point2 PointAt(const Polyline2& path, double s);

private:
  /// The eroded outline's field: positive inside the eroded foreground, 0 on its outline.
  double Field(const Point2& p) const;
  Point2 ProjectOntoOutline(Point2 p) const;

  KnifePathOptions Options;
  KnifeFrame KnifeFrameValue;
  KnifeImage Picture;
  KnifeMode PathMode = KnifeMode::Normal;
  double R = 0.0;
  int Side = 1;
  double XMin = 0.0, XMax = 0.0;
  Polyline2 Points;
  Point2 Heading{ 1.0, 0.0 };
  double Length = 0.0;
  bool Following = false;
};
}

#endif
