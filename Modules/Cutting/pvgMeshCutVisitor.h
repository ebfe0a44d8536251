// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgMeshCutVisitor.h
 * @brief Private to PVG::Cutting: what pvg::CutSolids learns from CGAL's corefinement as it
 * runs: the patch of every new face, the face it was split from, and the intersection node
 * each new vertex is.
 */
#ifndef pvgMeshCutVisitor_h
#define pvgMeshCutVisitor_h

#include "pvgCGALTypes.h"

#include <CGAL/Polygon_mesh_processing/corefinement.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <numeric>
#include <unordered_map>
#include <vector>

namespace pvg
{
namespace cgal
{
/// Hands a split face's patch label on to the faces corefinement makes from it, and records
/// each new face's original face and each new vertex's intersection node.
struct PatchVisitor : public CGAL::Polygon_mesh_processing::Corefinement::Default_visitor<Mesh>
{
  const Mesh* Target = nullptr;
  Mesh::Property_map<Face, int> Patches;
  std::shared_ptr<int> Current = std::make_shared<int>(SurfacePatch);
  /// The vertex each intersection node became in the solid's band and in the surface: the
  /// same exact point, matched without comparing points (equal lazy-exact points can only be
  /// told equal by exact arithmetic).
  std::shared_ptr<std::unordered_map<std::size_t, Vertex>> SolidNodes =
    std::make_shared<std::unordered_map<std::size_t, Vertex>>();
  std::shared_ptr<std::unordered_map<Vertex, std::size_t>> SurfaceNodes =
    std::make_shared<std::unordered_map<Vertex, std::size_t>>();

  /// Per face of the band (0) and of the surface (1): the face it was split from.
  std::shared_ptr<std::vector<std::uint32_t>> Origins[2] = {
    std::make_shared<std::vector<std::uint32_t>>(), std::make_shared<std::vector<std::uint32_t>>()
  };
  std::shared_ptr<std::uint32_t> CurrentOrigin = std::make_shared<std::uint32_t>(0);

  void before_subface_creations(Face f, Mesh& tm)
  {
    if (&tm == this->Target)
    {
      *this->Current = this->Patches[f];
    }
    std::vector<std::uint32_t>& origins = *this->Origins[&tm == this->Target ? 0 : 1];
    const std::size_t i = f;
    *this->CurrentOrigin = i < origins.size() ? origins[i] : static_cast<std::uint32_t>(i);
  }
  void after_subface_created(Face f, Mesh& tm)
  {
    if (&tm == this->Target)
    {
      this->Patches[f] = *this->Current;
    }
    std::vector<std::uint32_t>& origins = *this->Origins[&tm == this->Target ? 0 : 1];
    const std::size_t i = f;
    if (i >= origins.size())
    {
      const std::size_t old = origins.size();
      origins.resize(std::max<std::size_t>(i + 1, 2 * old));
      std::iota(origins.begin() + static_cast<std::ptrdiff_t>(old), origins.end(),
                static_cast<std::uint32_t>(old));
    }
    origins[i] = *this->CurrentOrigin;
  }
  void new_vertex_added(std::size_t node, Vertex v, const Mesh& tm)
  {
    if (&tm == this->Target)
    {
      this->SolidNodes->emplace(node, v);
    }
    else
    {
      this->SurfaceNodes->emplace(v, node);
    }
  }
};

}
}

#endif
