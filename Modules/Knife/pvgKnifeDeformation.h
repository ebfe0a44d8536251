// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgKnifeDeformation.h
 * @brief The flap of a snick turned about the blade (the knife's deformation).
 *
 * Owada, "Practical Volume Graphics", section 7.2 ("Deformation", figure 7.10) and 7.2.1
 * ("Deformation algorithm"): stopping the mouse while dragging snicks the model along the path
 * so far; moving again deforms one part: "vertices on the newly created cross-section are
 * rotated around the blade of the knife at that moment. The rotation angle is proportional to
 * the distance from the axis", and every other vertex of that part takes the rotation of its
 * closest cross-section vertex. Dragging along +y deforms the part nearer the viewer, otherwise
 * the farther one (chosen by the caller).
 *
 * Here a cross-section vertex is a vertex of the part's cap triangles that lies on the cutting
 * surface behind the blade (its nearest point on the path comes before the blade's). Vertex c
 * turns about the blade's line (through the blade, along the knife's x) by
 * theta(c) = Kappa * d(c), d its distance from that line, in the sense that opens the flap:
 * away from the other part. The nearest cross-section vertex of every other vertex is found
 * once, when the snick is made, so that each update is one rotation per vertex.
 */
#ifndef pvgKnifeDeformation_h
#define pvgKnifeDeformation_h

#include "PVGKnifeModule.h"
#include "pvgKnifeFrame.h"
#include "pvgStrokeGeometry.h"

#include <vector>

namespace pvg
{
struct KnifeDeformationOptions
{
  /// The farthest cross-section vertex turns by the mouse's motion (world units at the knife)
  /// divided by its distance from the blade, as if the user dragged the flap's tip; at most
  /// this angle (radians).
  double MaximumAngle = 3.14159265358979323846 / 2.0;
};

class PVGKNIFE_EXPORT KnifeDeformation
{
public:
  /**
   * Prepares the deformation of `part` (the piece that turns). `frame` is the knife's frame,
   * `path` the path the cutting surface was swept along, in knife coordinates (y, z; see
   * KnifePath::CuttingSurface), `blade` where the blade was when the mouse stopped, `side` the
   * part's side of the cut (+1: along X × t).
   * Throws pvg::InputError when the part has no cross-section vertex behind the blade.
   */
  KnifeDeformation(const IndexedMesh& part, const KnifeFrame& frame, const Polyline2& path,
                   const Point2& blade, int side,
                   const KnifeDeformationOptions& options = KnifeDeformationOptions());

  /// The angle per unit distance from the blade for a mouse motion of `motion` world units.
  double KappaForMotion(double motion) const;
  /// The part with every vertex turned: cross-section vertices by Kappa * distance.
  IndexedMesh Apply(double kappa) const;

  const std::vector<int>& CrossSection() const { return this->Section; }
  /// Index into CrossSection() of the cross-section vertex each vertex follows.
  const std::vector<int>& Nearest() const { return this->Follows; }
  /// A vertex's distance from the blade's line.
  double AxisDistance(const Vec3& point) const;
  const Vec3& AxisPoint() const { return this->Blade; }
  /// The rotation axis (unit, ±X): positive angles open the flap.
  const Vec3& Axis() const { return this->Direction; }
  /// Largest distance of a cross-section vertex from the blade's line.
  double Reach() const { return this->MaxDistance; }

private:
  IndexedMesh Part;
  KnifeDeformationOptions Options;
  Vec3 Blade{ 0, 0, 0 };
  Vec3 Direction{ 1, 0, 0 };
  Vec3 X{ 1, 0, 0 };
  std::vector<int> Section;      ///< vertex ids of the cross-section
  std::vector<int> Follows;      ///< per vertex: index into Section
  std::vector<double> Distances; ///< per Section entry: distance from the axis
  double MaxDistance = 0.0;
};
}

#endif
