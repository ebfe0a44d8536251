// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgContourStack.h
 * @brief A stack of traced contours on parallel slices: the contour stack JSON format
 * (Documentation/formats.md) `{"slices":[{"z":z, "contours":[[[x,y],...], ...]}, ...]}` in world
 * units, its validation, and conversion to and from vtkPolyData (one closed polyline per contour,
 * at its slice's z).
 */
#ifndef pvgContourStack_h
#define pvgContourStack_h

#include "PVGTopologyModule.h"
#include "pvgContourGeometry.h"

#include <string>
#include <vector>

class vtkPolyData;

namespace pvg
{
struct ContourSlice
{
  double Z = 0.0;
  std::vector<Polygon2> Contours;
};

struct ContourStack
{
  std::vector<ContourSlice> Slices; ///< sorted by increasing z once validated
};

/// Limits of what is read: a contour stack file's size, and the points of one contour (the
/// validation is quadratic in a contour's points and the tiling is their product).
constexpr double MaximumContourStackBytes = 64.0 * 1024 * 1024;
constexpr int MaximumContourPoints = 2000;
constexpr int MaximumSlicePoints = 20000;

/// Parses contour stack JSON; `source` names it in error messages. Validates (see below).
PVGTOPOLOGY_EXPORT ContourStack ParseContourStack(const std::string& text,
                                                  const std::string& source);
PVGTOPOLOGY_EXPORT ContourStack ReadContourStackFile(const std::string& path);
PVGTOPOLOGY_EXPORT std::string FormatContourStack(const ContourStack& stack);
/// Written atomically.
PVGTOPOLOGY_EXPORT void WriteContourStackFile(const std::string& path, const ContourStack& stack);

/// Sorts slices by z and checks them, throwing pvg::InputError whose message names the
/// slice (by index in the input and z) and the contour: fewer than 3 distinct points, a
/// self-intersecting or self-touching contour, two contours crossing or touching, two slices
/// at one height, non-finite coordinates, more than MaximumContourPoints
/// points in a contour or MaximumSlicePoints in a slice. Consecutive duplicate points are dropped
/// first.
PVGTOPOLOGY_EXPORT void ValidateContourStack(ContourStack& stack, const std::string& source);

/// Closed polylines (one cell per contour) at z; cell data "slice" and "contour".
PVGTOPOLOGY_EXPORT void ContourStackToPolyData(const ContourStack& stack, vtkPolyData* output);
/// Groups the polyline/polygon cells of `input` into slices by their z (within `tolerance`
/// of the slice's first z); a closing point equal to the first is dropped. Not validated.
PVGTOPOLOGY_EXPORT ContourStack ContourStackFromPolyData(vtkPolyData* input,
                                                         double tolerance = 1e-6);
}

#endif
