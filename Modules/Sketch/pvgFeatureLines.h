// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Feature lines of a triangle mesh for the sketch model's non-photorealistic display
// (dissertation, section 3.4): view-dependent silhouettes, boundaries and creases, chained into
// polylines, and polylines split into dashes measured in display pixels. Plain C++ so that
// GoogleTest can check it without a render window; vtkPVGSketchNPRScene drives it.
#ifndef pvgFeatureLines_h
#define pvgFeatureLines_h

#include "PVGSketchModule.h"

#include <array>
#include <cstdint>
#include <vector>

namespace pvg
{
using Point3 = std::array<double, 3>;
using Point2 = std::array<double, 2>;

/// One undirected edge of a triangle mesh: its ends A < B and the third points C, D of the
/// (first) two triangles that share it (D = -1 on a boundary). NonManifold: more than two.
struct MeshEdge
{
  std::int64_t A = -1, B = -1, C = -1, D = -1;
  bool NonManifold = false;
};

/// The unique edges of a triangle list (each triangle three point ids).
PVGSKETCH_EXPORT std::vector<MeshEdge> BuildMeshEdges(
  const std::vector<std::array<std::int64_t, 3>>& triangles);

/// Edge classes (bit flags) returned by ClassifyEdges.
enum FeatureEdgeFlags : unsigned char
{
  FeatureSilhouette = 1, ///< the two triangles lie on the same side of the eye plane
  FeatureBoundary = 2,   ///< one triangle (or more than two: non-manifold)
  FeatureCrease = 4      ///< dihedral angle above the feature angle
};

/// The view: an eye point (perspective) or a direction of projection (parallel).
struct FeatureView
{
  Point3 Eye{ { 0, 0, 1 } };
  Point3 Direction{ { 0, 0, -1 } }; ///< camera to focal point; used when Parallel
  bool Parallel = false;
};

/// Classifies every edge. Silhouettes do not depend on the triangles' winding: an edge AB is a
/// silhouette when C and D lie on the same side of the plane through the eye and AB (through AB
/// along the direction of projection for a parallel view), i.e. the surface folds over there as
/// seen from the eye. Creases compare the normals of ABC and BAD (orientation-free too) against
/// `featureAngleDegrees`.
PVGSKETCH_EXPORT std::vector<unsigned char> ClassifyEdges(const std::vector<Point3>& points,
                                                          const std::vector<MeshEdge>& edges,
                                                          const FeatureView& view,
                                                          double featureAngleDegrees);

/// Only the crease flags (view-independent), computed once per mesh.
PVGSKETCH_EXPORT std::vector<unsigned char> CreaseEdges(const std::vector<Point3>& points,
                                                        const std::vector<MeshEdge>& edges,
                                                        double featureAngleDegrees);

/// Chains the selected edges into polylines of point ids, joining edges through points where
/// exactly two selected edges meet; closed loops repeat their first id at the end.
PVGSKETCH_EXPORT std::vector<std::vector<std::int64_t>> ChainEdges(
  const std::vector<MeshEdge>& edges, const std::vector<bool>& selected);

/// Splits a polyline into dashes `dash` pixels long separated by `gap` pixels, measured along
/// the arc length of its display positions (one per world point), starting with a dash at
/// `phase` pixels into the pattern. Each dash is a list of world points, interpolated linearly
/// where a dash starts or ends inside a segment. A polyline shorter than one dash is one dash.
PVGSKETCH_EXPORT std::vector<std::vector<Point3>> SplitIntoDashes(
  const std::vector<Point3>& world, const std::vector<Point2>& display, double dash, double gap,
  double phase = 0.0);
}

#endif
