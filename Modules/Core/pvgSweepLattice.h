// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgSweepLattice.h
 * @brief The sweep surface of a stroke: the stroke pushed along the view through a volume.
 *
 * Owada, "Practical Volume Graphics", section 6.3.1, steps 1-3: the stroke is swept along the
 * depth direction to a curved surface covering the whole volume, parameterised with x along
 * depth (x = 0 on the edge nearest the camera) and y along the stroke (y = 0 at its first
 * point), and sampled at lattice points whose interval is a fraction (0.3 %) of the diameter of
 * the volume's bounding sphere. Along the stroke the interval is exact at the depth of the
 * volume's centre (the dissertation's footnote: perspective stretches it slightly elsewhere).
 */
#ifndef pvgSweepLattice_h
#define pvgSweepLattice_h

#include "PVGCoreModule.h"
#include "pvgCamera.h"
#include "pvgStrokeGeometry.h"

#include <vector>

namespace pvg
{
struct SweepOptions
{
  /// Lattice interval as a fraction of the bounding-sphere diameter (dissertation: 0.3 %).
  double StepFraction = 0.003;
  /// Refuse lattices with more points than this (a guard against absurd inputs).
  std::size_t MaximumPoints = 50000000;
};

struct PVGCORE_EXPORT SweepLattice
{
  int DepthSamples = 0;       ///< X_max: lattice points along depth (index i)
  int StrokeSamples = 0;      ///< Y_max: lattice points along the stroke (index j)
  double Step = 0.0;          ///< lattice interval in world units
  double NearDepth = 0.0;     ///< depth of row i = 0 along the view direction
  double PixelsPerStep = 0.0; ///< lattice interval along the stroke, in display pixels
  bool Closed = false;
  Polyline2 DisplayPoints;  ///< the resampled stroke, one display point per column j
  std::vector<Vec3> Points; ///< L_ij at index i + DepthSamples * j
  /// Unit normals of the sweep surface, pointing to the right-hand side of the drawing
  /// direction as seen on screen (the inside of a clockwise stroke).
  std::vector<Vec3> Normals;

  std::size_t Index(int i, int j) const
  {
    return static_cast<std::size_t>(i) + static_cast<std::size_t>(this->DepthSamples) * j;
  }
  const Vec3& Point(int i, int j) const { return this->Points[this->Index(i, j)]; }
  const Vec3& Normal(int i, int j) const { return this->Normals[this->Index(i, j)]; }
  /// Depth of row i along the view direction.
  double DepthOf(int i) const { return this->NearDepth + this->Step * i; }
};

/**
 * Builds the sweep lattice of a stroke through the axis-aligned box `bounds`
 * (xmin, xmax, ymin, ymax, zmin, zmax). Throws pvg::InputError when the stroke has fewer than
 * 2 points, its camera is invalid or inside the box, the box is empty, or no ray of the stroke
 * passes through the box ("the stroke misses the volume").
 */
PVGCORE_EXPORT SweepLattice BuildSweepLattice(const Stroke& stroke, const double bounds[6],
                                              const SweepOptions& options = SweepOptions());
}

#endif
