// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgSolidMesh.h
 * @brief A closed, manifold, self-intersection-free triangle mesh held with exact coordinates.
 *
 * The cutting cores of PVG::Cutting (Owada, "Practical Volume Graphics", chapters 4 and 7: a
 * model made of closed surfaces is cut anywhere) work on solids: triangle meshes that bound a
 * volume. CGAL's corefinement needs exactly that (closed, manifold, no self-intersection), so
 * a SolidMesh is validated once, when it is made from a pvg::IndexedMesh, and every piece a
 * cut makes is a SolidMesh again, valid by construction and kept in CGAL's exact kernel, so
 * that chained cuts need neither a new check nor suffer from rounding.
 *
 * Each triangle carries a patch label: pvg::SurfacePatch for the model's own surface,
 * pvg::CapPatch for a cut face (a cap), so that sections can be textured.
 */
#ifndef pvgSolidMesh_h
#define pvgSolidMesh_h

#include "PVGCuttingModule.h"
#include "pvgCamera.h" // pvg::Vec3

#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace pvg
{
/// Patch labels of a solid's triangles.
enum PatchLabel : int
{
  SurfacePatch = 0, ///< the model's own surface
  CapPatch = 1      ///< a face made by a cut (part of the cutting surface inside the model)
};

/// A triangle mesh in double coordinates: how meshes enter and leave the cutting cores.
struct PVGCUTTING_EXPORT IndexedMesh
{
  std::vector<Vec3> Points;
  std::vector<std::array<int, 3>> Triangles;
  /// One label per triangle (pvg::PatchLabel); empty means every triangle is SurfacePatch.
  std::vector<int> Patches;
};

struct SolidOptions
{
  /// Check the whole mesh for self-intersections (CGAL's does_self_intersect). Turning it off
  /// is for callers that checked already; corefinement still checks near every cut.
  bool CheckSelfIntersection = true;
};

class PVGCUTTING_EXPORT SolidMesh
{
public:
  SolidMesh();
  ~SolidMesh();
  SolidMesh(const SolidMesh& other);
  SolidMesh& operator=(const SolidMesh& other);
  SolidMesh(SolidMesh&& other) noexcept;
  SolidMesh& operator=(SolidMesh&& other) noexcept;

  /**
   * Validates and converts a mesh. Points with identical coordinates are merged and unused
   * points dropped (lossless: STL and some PLY files repeat points). Throws pvg::InputError,
   * one line beginning with `name`, when the mesh is empty, has indices out of range,
   * non-finite or degenerate (zero-area) triangles, an edge shared by more than two triangles
   * or a vertex where two fans meet (not manifold), triangles oriented inconsistently, holes
   * (not closed), self-intersections, or no volume. A mesh oriented inwards is turned outwards.
   */
  static SolidMesh FromIndexedMesh(const IndexedMesh& mesh, const std::string& name,
                                   const SolidOptions& options = SolidOptions());

  /// The mesh with coordinates rounded to doubles, patch labels included.
  IndexedMesh ToIndexedMesh() const;

  const std::string& Name() const;
  std::size_t NumberOfVertices() const;
  std::size_t NumberOfTriangles() const;
  /// Triangles labelled pvg::CapPatch.
  std::size_t NumberOfCapTriangles() const;
  /// Enclosed volume (CGAL's exact volume, rounded once); positive for a solid.
  double Volume() const;
  /// Axis-aligned bounds (xmin, xmax, ymin, ymax, zmin, zmax).
  std::array<double, 6> Bounds() const;

  ///@{
  /// Checks of the invariants, for tests and reports: every edge in exactly two triangles and
  /// every vertex a single fan; CGAL's exact self-intersection test (slow on large meshes).
  bool IsClosedManifold() const;
  bool SelfIntersects() const;
  ///@}

  struct Impl;
  Impl& Internal();
  const Impl& Internal() const;
  explicit SolidMesh(std::unique_ptr<Impl> impl);

private:
  std::unique_ptr<Impl> Data;
};

/**
 * A preparation step for scanned meshes with holes (the Stanford bunny has five, on its
 * base): merges identical points and fills every hole (a cycle of border edges) with CGAL's
 * triangulate_hole (Liepa, "Filling holes in meshes", SGP 2003: the triangulation of least
 * dihedral-angle weight, then area). New triangles are labelled pvg::SurfacePatch. Throws
 * pvg::InputError (naming `name`) for meshes that are not manifold triangle surfaces. The
 * result still has to pass SolidMesh::FromIndexedMesh (a filled hole may self-intersect).
 */
PVGCUTTING_EXPORT IndexedMesh CloseHoles(const IndexedMesh& mesh, const std::string& name,
                                         std::size_t* holesClosed = nullptr);
}

#endif
