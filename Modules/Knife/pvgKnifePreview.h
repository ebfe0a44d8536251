// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgKnifePreview.h
 * @brief The preview of the cut under the moving knife: the curve where the blade's swept
 * surface will meet the model, without cutting it.
 *
 * Owada, "Practical Volume Graphics", section 7.2: the user drags the knife and sees where it
 * goes before releasing. Corefining the model on every mouse move would be too slow; the curve
 * itself is cheap because the swept surface is a path in the knife's y-z plane extruded along
 * x: a triangle meets it exactly where its projection along x meets the path, and each such
 * point lifts back onto the triangle's plane. The projections are computed once, when the knife
 * is put; each move bins the path's segments into a grid over their extent and clips them
 * against the triangles whose boxes reach a non-empty cell.
 */
#ifndef pvgKnifePreview_h
#define pvgKnifePreview_h

#include "PVGKnifeModule.h"
#include "pvgKnifeFrame.h"
#include "pvgStrokeGeometry.h"

#include <vector>

namespace pvg
{
class PVGKNIFE_EXPORT KnifePreview
{
public:
  /// Projects the model's vertices into the knife's frame (once, when the knife is put).
  KnifePreview(const IndexedMesh& model, const KnifeFrame& frame);

  /// Segments (world coordinates) of the curve where the surface swept along `path` (knife
  /// coordinates y, z) meets the model: one per triangle and path segment that cross.
  std::vector<std::array<Vec3, 2>> Section(const Polyline2& path) const;

private:
  const IndexedMesh& Model;
  KnifeFrame Frame;
  std::vector<Vec3> Local; ///< each vertex in knife coordinates
};
}

#endif
