// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Cutting solids by a surface: CGAL corefinement (exact kernel), then exact side tests at the
// intersection edges and assembly of closed pieces with caps (see pvgMeshCut.h).
#include "pvgMeshCut.h"

#include "pvgCGALTypes.h"
#include "pvgError.h"
#include "pvgMeshBand.h"
#include "pvgMeshCutVisitor.h"

#include <CGAL/Polygon_mesh_processing/corefinement.h>

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <numeric>
#include <unordered_map>

namespace PMP = CGAL::Polygon_mesh_processing;

namespace pvg
{
namespace
{
using cgal::Face;
using cgal::Halfedge;
using cgal::Mesh;
using cgal::Point;
using cgal::Vertex;

struct UnionFind
{
  std::vector<std::size_t> Parent;
  explicit UnionFind(std::size_t n)
    : Parent(n)
  {
    std::iota(this->Parent.begin(), this->Parent.end(), std::size_t(0));
  }
  std::size_t Find(std::size_t x)
  {
    while (this->Parent[x] != x)
    {
      this->Parent[x] = this->Parent[this->Parent[x]];
      x = this->Parent[x];
    }
    return x;
  }
  void Join(std::size_t a, std::size_t b)
  {
    a = this->Find(a);
    b = this->Find(b);
    if (a != b)
    {
      this->Parent[std::max(a, b)] = std::min(a, b); // smallest index leads: deterministic
    }
  }
};

/// Faces connected across edges that are not intersection edges; returns the number of parts.
std::size_t LabelPatches(const Mesh& mesh, const Mesh::Property_map<cgal::Edge, bool>& cut,
                         std::vector<int>& label)
{
  label.assign(mesh.num_faces(), -1);
  std::vector<Face> stack;
  int next = 0;
  for (Face seed : mesh.faces())
  {
    if (label[seed] >= 0)
    {
      continue;
    }
    label[seed] = next;
    stack.push_back(seed);
    while (!stack.empty())
    {
      const Face f = stack.back();
      stack.pop_back();
      for (Halfedge h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh))
      {
        if (cut[mesh.edge(h)])
        {
          continue;
        }
        const Face g = mesh.face(mesh.opposite(h));
        if (g != Mesh::null_face() && label[g] < 0)
        {
          label[g] = next;
          stack.push_back(g);
        }
      }
    }
    ++next;
  }
  return static_cast<std::size_t>(next);
}

/// The vertex of h's face that is not on h.
const Point& Apex(const Mesh& mesh, Halfedge h)
{
  return mesh.point(mesh.target(mesh.next(h)));
}

/**
 * Side of point r with respect to a surface that, around edge (a, b), is made of triangle
 * (a, b, p) and triangle (b, a, q), consistently oriented: POSITIVE where the normals point,
 * NEGATIVE behind, ZERO when r lies on the plane of either triangle (a degenerate contact).
 * Exact (CGAL's orientation predicate on the exact kernel).
 */
CGAL::Sign WedgeSide(const Point& a, const Point& b, const Point& p, const Point& q, const Point& r,
                     bool flat = false)
{
  const CGAL::Orientation s1 = CGAL::orientation(a, b, p, r);
  const CGAL::Orientation s2 = CGAL::orientation(b, a, q, r);
  if (s1 == CGAL::COPLANAR || s2 == CGAL::COPLANAR)
  {
    return CGAL::ZERO;
  }
  // `flat`: the two triangles were split from one, so they are coplanar and the fold's
  // orientation is known to be zero (computing it on constructed points takes the exact
  // arithmetic: the interval filter cannot decide an exact zero).
  const CGAL::Orientation fold = flat ? CGAL::COPLANAR : CGAL::orientation(a, b, p, q);
  if (fold == CGAL::POSITIVE) // a valley seen from the positive side: the positive wedge is convex
  {
    return (s1 == CGAL::POSITIVE && s2 == CGAL::POSITIVE) ? CGAL::POSITIVE : CGAL::NEGATIVE;
  }
  if (fold == CGAL::NEGATIVE) // a ridge: the positive side is the reflex wedge
  {
    return (s1 == CGAL::POSITIVE || s2 == CGAL::POSITIVE) ? CGAL::POSITIVE : CGAL::NEGATIVE;
  }
  return s1 == s2 ? static_cast<CGAL::Sign>(s1) : CGAL::ZERO; // flat
}

struct LessPoint
{
  bool operator()(const Point& a, const Point& b) const
  {
    return CGAL::compare_xyz(a, b) == CGAL::SMALLER;
  }
};

std::uint64_t Key(std::uint32_t a, std::uint32_t b)
{
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

/// Builds one piece per group of patches (see CutSolids).
struct PieceBuilder
{
  Mesh Output;
  Mesh::Property_map<Face, int> Patches;
  std::vector<Vertex> FromSolid; // by key (see CutOne's keyOf), null until added
  std::unordered_map<std::uint32_t, Vertex> FromSurface;
  int Side = Uncut;
  PieceBuilder()
    : Patches(cgal::PatchMap(Output))
  {
  }
  Vertex MapSolid(std::uint32_t key, const Point& p)
  {
    if (key >= this->FromSolid.size())
    {
      this->FromSolid.resize(std::max<std::size_t>(key + 1, 2 * this->FromSolid.size()),
                             Mesh::null_vertex());
    }
    Vertex& v = this->FromSolid[key];
    if (v == Mesh::null_vertex())
    {
      v = this->Output.add_vertex(p);
    }
    return v;
  }
  Vertex Map(std::unordered_map<std::uint32_t, Vertex>& map, std::uint32_t v, const Point& p)
  {
    auto inserted = map.emplace(v, Vertex());
    if (inserted.second)
    {
      inserted.first->second = this->Output.add_vertex(p);
    }
    return inserted.first->second;
  }
  void AddFace(Vertex a, Vertex b, Vertex c, int patch)
  {
    const Face f = this->Output.add_face(a, b, c);
    if (f == Mesh::null_face())
    {
      throw Error("cut: a piece would not be manifold (a degenerate contact with the surface)");
    }
    this->Patches[f] = patch;
  }
};

struct SolidCut
{
  // A deque: pieces are added while others are filled, and a PieceBuilder must not move
  // (its patch map points into its mesh; Surface_mesh's copy would leave it dangling).
  std::deque<PieceBuilder> Pieces;
  std::size_t SectionEdges = 0;
};

SolidCut CutOne(const SolidMesh& solid, const Mesh& surface, const CutOptions& options)
{
  const Mesh& full = solid.Internal().Mesh;
  const std::uint32_t fullVertices = static_cast<std::uint32_t>(full.num_vertices());
  std::vector<char> inBand = cgal::TightBandFaces(full, surface);
  Mesh m;
  std::vector<std::uint32_t> bandToFull; // band vertex -> solid vertex, for the band's own
  if (!cgal::ExtractBand(full, inBand, m, bandToFull))
  {
    // Two fans of the band meet at a vertex: corefine the whole solid instead.
    m = full;
    inBand.assign(full.num_faces(), 1);
    bandToFull.resize(fullVertices);
    std::iota(bandToFull.begin(), bandToFull.end(), 0u);
  }
  if (m.is_empty())
  {
    return SolidCut(); // nothing of the solid near the surface
  }
  Mesh s = surface;
  auto mCut = m.add_property_map<cgal::Edge, bool>("e:pvg_cut", false).first;
  auto sCut = s.add_property_map<cgal::Edge, bool>("e:pvg_cut", false).first;
  cgal::PatchVisitor visitor;
  visitor.Target = &m;
  visitor.Patches = cgal::PatchMap(m);
  visitor.Origins[0]->resize(m.num_faces());
  std::iota(visitor.Origins[0]->begin(), visitor.Origins[0]->end(), 0u);
  visitor.Origins[1]->resize(s.num_faces());
  std::iota(visitor.Origins[1]->begin(), visitor.Origins[1]->end(), 0u);
  try
  {
    PMP::corefine(
      m, s,
      CGAL::parameters::edge_is_constrained_map(mCut).visitor(visitor).throw_on_self_intersection(
        options.CheckSelfIntersectionNearCut),
      CGAL::parameters::edge_is_constrained_map(sCut));
  }
  catch (const PMP::Corefinement::Self_intersection_exception&)
  {
    throw InputError(solid.Name() + " or the cutting surface intersects itself near the cut");
  }

  SolidCut result;
  std::vector<Halfedge> mEdges, sEdges;
  for (cgal::Edge e : m.edges())
  {
    if (mCut[e])
    {
      mEdges.push_back(m.halfedge(e));
    }
  }
  for (cgal::Edge e : s.edges())
  {
    if (sCut[e])
    {
      sEdges.push_back(s.halfedge(e));
    }
  }
  result.SectionEdges = mEdges.size();
  // An intersection curve reaching the surface's border: the surface ends inside the solid
  // (or on it) instead of cutting through.
  for (Halfedge h : sEdges)
  {
    if (s.is_border(s.source(h)) || s.is_border(s.target(h)))
    {
      throw InputError("the cutting surface ends inside " + solid.Name() +
                       ": extend it past the model");
    }
  }

  std::vector<int> mPatch, sPatch;
  const std::size_t mParts = LabelPatches(m, mCut, mPatch);
  const std::size_t sParts = LabelPatches(s, sCut, sPatch);

  // The surface's vertices on the intersection curves, matched to the solid's exactly: by the
  // intersection node both became; by their points (exact comparisons, slow) only for the
  // vertices corefinement did not make in both meshes (a vertex of one lying on the other).
  std::map<Point, Vertex, LessPoint> onCurve;
  std::unordered_map<std::uint32_t, Vertex> surfaceToSolid;
  auto toSolid = [&](Vertex v) {
    auto cached = surfaceToSolid.find(v);
    if (cached != surfaceToSolid.end())
    {
      return cached->second;
    }
    const auto node = visitor.SurfaceNodes->find(v);
    if (node != visitor.SurfaceNodes->end())
    {
      const auto solidVertex = visitor.SolidNodes->find(node->second);
      if (solidVertex != visitor.SolidNodes->end())
      {
        surfaceToSolid.emplace(v, solidVertex->second);
        return solidVertex->second;
      }
    }
    if (onCurve.empty())
    {
      for (Halfedge h : mEdges)
      {
        onCurve.emplace(m.point(m.source(h)), m.source(h));
        onCurve.emplace(m.point(m.target(h)), m.target(h));
      }
    }
    auto found = onCurve.find(s.point(v));
    if (found == onCurve.end())
    {
      throw Error("cut: an intersection vertex of the cutting surface has no match on " +
                  solid.Name());
    }
    surfaceToSolid.emplace(v, found->second);
    return found->second;
  };
  std::unordered_map<std::uint64_t, Halfedge> surfaceEdge; // solid vertices a->b: surface a->b
  for (Halfedge h : sEdges)
  {
    surfaceEdge.emplace(Key(toSolid(s.source(h)), toSolid(s.target(h))), h);
    surfaceEdge.emplace(Key(toSolid(s.target(h)), toSolid(s.source(h))), s.opposite(h));
  }

  // Sides of the solid's patches, inside/outside of the surface's, and how they join.
  std::vector<int> restPart;
  const std::size_t restParts = cgal::LabelRest(full, inBand, restPart);
  std::vector<int> mSide(mParts, Uncut);
  std::vector<int> sInside(sParts, -1); // -1 unknown, 0 outside, 1 inside
  // Nodes: the band's patches, the rest's parts, and each surface patch once per side.
  const std::size_t nodes = mParts + restParts + 2 * sParts;
  UnionFind groups(nodes);
  auto capNode = [&](std::size_t part, int side) {
    return mParts + restParts + 2 * part + (side > 0 ? 1 : 0);
  };
  // The band's border edges are edges of the solid, never split (the faces beyond them are
  // separated from every cutting triangle): join each band patch to the rest's part beyond it.
  for (Halfedge h : m.halfedges())
  {
    if (!m.is_border(h))
    {
      continue;
    }
    const std::size_t a = m.source(h), b = m.target(h);
    if (a >= bandToFull.size() || b >= bandToFull.size())
    {
      throw Error("cut: an edge on the border of the band of " + solid.Name() + " was split");
    }
    const auto beyond = CGAL::halfedge(Vertex(bandToFull[a]), Vertex(bandToFull[b]), full);
    const Face f = beyond.second ? full.face(beyond.first) : Mesh::null_face();
    if (f == Mesh::null_face() || inBand[f])
    {
      throw Error("cut: the border of the band of " + solid.Name() + " has no match");
    }
    groups.Join(mPatch[m.face(m.opposite(h))], mParts + restPart[f]);
  }
  // A patch met again at another edge must get the same answer; otherwise the surface only
  // grazes the solid somewhere (a tangent contact).
  auto setOnce = [&](int& slot, int value, int unset) {
    if (slot != unset && slot != value)
    {
      throw InputError("the cutting surface touches " + solid.Name() +
                       " without crossing it cleanly (tangent contact); move it slightly");
    }
    slot = value;
  };
  const std::string tangent =
    "the cutting surface runs tangent to " + solid.Name() + " along the cut; move it slightly";
  auto origin = [&](int which, Face f) -> std::uint32_t {
    const std::vector<std::uint32_t>& origins = *visitor.Origins[which];
    const std::size_t i = f;
    return i < origins.size() ? origins[i] : static_cast<std::uint32_t>(i);
  };
  for (Halfedge h : mEdges)
  {
    const Vertex a = m.source(h), b = m.target(h);
    auto found = surfaceEdge.find(Key(a, b));
    if (found == surfaceEdge.end())
    {
      throw Error("cut: an intersection edge of " + solid.Name() + " has no match on the surface");
    }
    const Halfedge hs = found->second; // a -> b on the surface
    const Face x1 = s.face(hs), x2 = s.face(s.opposite(hs));
    const Face fa = m.face(h), fb = m.face(m.opposite(h));
    if (x1 == Mesh::null_face() || x2 == Mesh::null_face())
    {
      throw InputError("the cutting surface ends on or inside " + solid.Name() +
                       ": extend it past the model");
    }
    const Point& pa = m.point(a);
    const Point& pb = m.point(b);
    const Point& sp = Apex(s, hs);
    const Point& sq = Apex(s, s.opposite(hs));
    const bool surfaceFlat = origin(1, x1) == origin(1, x2);
    const bool solidFlat = origin(0, fa) == origin(0, fb);
    const CGAL::Sign sideA = WedgeSide(pa, pb, sp, sq, Apex(m, h), surfaceFlat);
    const CGAL::Sign sideB = WedgeSide(pa, pb, sp, sq, Apex(m, m.opposite(h)), surfaceFlat);
    const Point& ma = Apex(m, h);
    const Point& mb = Apex(m, m.opposite(h));
    const CGAL::Sign in1 = WedgeSide(pa, pb, ma, mb, sp, solidFlat);
    const CGAL::Sign in2 = WedgeSide(pb, pa, mb, ma, sq, solidFlat);
    if (sideA == CGAL::ZERO || sideB == CGAL::ZERO || in1 == CGAL::ZERO || in2 == CGAL::ZERO)
    {
      throw InputError(tangent);
    }
    setOnce(mSide[mPatch[fa]], sideA == CGAL::POSITIVE ? PositiveSide : NegativeSide, Uncut);
    setOnce(mSide[mPatch[fb]], sideB == CGAL::POSITIVE ? PositiveSide : NegativeSide, Uncut);
    const int x1Inside = in1 == CGAL::NEGATIVE ? 1 : 0;
    const int x2Inside = in2 == CGAL::NEGATIVE ? 1 : 0;
    setOnce(sInside[sPatch[x1]], x1Inside, -1);
    setOnce(sInside[sPatch[x2]], x2Inside, -1);
    if (sideA == sideB)
    {
      // The surface touches the solid here without passing through: the solid's two patches
      // stay together, and no cap may meet this edge.
      if (x1Inside || x2Inside)
      {
        throw InputError(tangent);
      }
      groups.Join(mPatch[fa], mPatch[fb]);
      continue;
    }
    if (x1Inside == x2Inside)
    {
      throw InputError(tangent);
    }
    // fa runs a->b; on the positive side its cap is the reversed surface, which must run b->a:
    // the inside triangle is x1 (a->b on the surface). The exact tests guarantee it.
    const Face inside = x1Inside ? x1 : x2;
    if ((sideA == CGAL::POSITIVE) != (x1Inside == 1))
    {
      throw Error("cut: inconsistent orientation at an intersection edge of " + solid.Name());
    }
    const int sa = sideA == CGAL::POSITIVE ? PositiveSide : NegativeSide;
    groups.Join(mPatch[fa], capNode(sPatch[inside], sa));
    groups.Join(mPatch[fb], capNode(sPatch[inside], -sa));
  }
  // A cap must be bordered by intersection curves only: a surface border inside the solid
  // would leave a piece open.
  for (Halfedge h : s.halfedges())
  {
    if (s.is_border(h) && sInside[sPatch[s.face(s.opposite(h))]] == 1)
    {
      throw InputError("the cutting surface ends inside " + solid.Name() +
                       ": extend it past the model");
    }
  }

  // The side of each group: that of its band patches (all agree, or the contact is tangent).
  std::vector<int> groupSide(nodes, Uncut);
  for (std::size_t p = 0; p < mParts; ++p)
  {
    if (mSide[p] != Uncut)
    {
      setOnce(groupSide[groups.Find(p)], mSide[p], Uncut);
    }
  }
  // Number the groups in order of their first solid face: deterministic pieces.
  std::vector<int> pieceOf(nodes, -1);
  auto pieceFor = [&](std::size_t node) -> PieceBuilder& {
    const std::size_t root = groups.Find(node);
    if (pieceOf[root] < 0)
    {
      pieceOf[root] = static_cast<int>(result.Pieces.size());
      result.Pieces.emplace_back();
      result.Pieces.back().Side = groupSide[root];
    }
    return result.Pieces[pieceOf[root]];
  };
  // Solid vertices keep their index as key; vertices corefinement made follow them.
  auto keyOf = [&](Vertex u) -> std::uint32_t {
    const std::size_t i = u;
    return i < bandToFull.size() ? bandToFull[i] : fullVertices + static_cast<std::uint32_t>(i);
  };
  const auto fullPatches = full.property_map<Face, int>(cgal::PatchProperty);
  for (Face f : full.faces())
  {
    if (inBand[f])
    {
      continue;
    }
    PieceBuilder& piece = pieceFor(mParts + restPart[f]);
    Vertex v[3];
    int k = 0;
    for (Vertex u : CGAL::vertices_around_face(full.halfedge(f), full))
    {
      v[k++] = piece.MapSolid(static_cast<std::uint32_t>(u), full.point(u));
    }
    piece.AddFace(v[0], v[1], v[2], fullPatches.second ? fullPatches.first[f] : SurfacePatch);
  }
  auto patches = cgal::PatchMap(m);
  for (Face f : m.faces())
  {
    PieceBuilder& piece = pieceFor(mPatch[f]);
    Vertex v[3];
    int k = 0;
    for (Vertex u : CGAL::vertices_around_face(m.halfedge(f), m))
    {
      v[k++] = piece.MapSolid(keyOf(u), m.point(u));
    }
    piece.AddFace(v[0], v[1], v[2], patches[f]);
  }
  for (Face g : s.faces())
  {
    if (sInside[sPatch[g]] != 1)
    {
      continue;
    }
    for (int side : { NegativeSide, PositiveSide })
    {
      PieceBuilder& piece = pieceFor(capNode(sPatch[g], side));
      Vertex v[3];
      int k = 0;
      for (Vertex u : CGAL::vertices_around_face(s.halfedge(g), s))
      {
        const auto solidVertex = surfaceToSolid.find(u);
        v[k++] = solidVertex != surfaceToSolid.end()
          ? piece.MapSolid(keyOf(solidVertex->second), s.point(u))
          : piece.Map(piece.FromSurface, u, s.point(u));
      }
      if (side == PositiveSide)
      {
        std::swap(v[1], v[2]);
      }
      piece.AddFace(v[0], v[1], v[2], CapPatch);
    }
  }
  return result;
}

/// True when the boxes overlap (closed intervals).
bool Overlap(const CGAL::Bbox_3& a, const CGAL::Bbox_3& b)
{
  return CGAL::do_overlap(a, b);
}

CGAL::Bbox_3 BoxOf(const Mesh& mesh)
{
  CGAL::Bbox_3 box;
  for (Vertex v : mesh.vertices())
  {
    box += mesh.point(v).bbox();
  }
  return box;
}
}

double MeshVolume(const IndexedMesh& mesh)
{
  if (mesh.Points.empty())
  {
    return 0.0;
  }
  Vec3 c{ 0, 0, 0 };
  for (const Vec3& p : mesh.Points)
  {
    c = Add(c, p);
  }
  c = Scale(c, 1.0 / mesh.Points.size());
  double six = 0.0;
  for (const auto& t : mesh.Triangles)
  {
    const Vec3 a = Sub(mesh.Points[t[0]], c);
    const Vec3 b = Sub(mesh.Points[t[1]], c);
    const Vec3 d = Sub(mesh.Points[t[2]], c);
    six += Dot(a, Cross(b, d));
  }
  return six / 6.0;
}

CutResult CutSolids(const std::vector<const SolidMesh*>& solids, const IndexedMesh& surface,
                    const std::string& surfaceName, const CutOptions& options)
{
  if (solids.empty())
  {
    throw InputError("cut: no model to cut");
  }
  const Mesh cutter = cgal::BuildMesh(surface, surfaceName, /*closed=*/false);
  if (cgal::SelfIntersects(cutter))
  {
    throw InputError(surfaceName + ": the cutting surface intersects itself");
  }
  const CGAL::Bbox_3 cutterBox = BoxOf(cutter);

  CutResult result;
  bool reached = false;
  for (std::size_t i = 0; i < solids.size(); ++i)
  {
    const SolidMesh& solid = *solids[i];
    result.SourceVolumes.push_back(solid.Volume());
    SolidCut cut;
    if (Overlap(BoxOf(solid.Internal().Mesh), cutterBox))
    {
      cut = CutOne(solid, cutter, options);
    }
    if (cut.SectionEdges == 0)
    {
      CutPiece whole{ solid, i, Uncut, result.SourceVolumes.back() };
      result.Pieces.push_back(std::move(whole));
      continue;
    }
    reached = true;
    result.SectionEdges += cut.SectionEdges;
    std::vector<CutPiece> pieces;
    for (PieceBuilder& built : cut.Pieces)
    {
      std::unique_ptr<SolidMesh::Impl> impl(new SolidMesh::Impl);
      impl->Mesh = std::move(built.Output);
      impl->Name = solid.Name();
      CutPiece piece{ SolidMesh(std::move(impl)), i, built.Side, 0.0 };
      piece.Volume = piece.Solid.Volume();
      pieces.push_back(std::move(piece));
    }
    std::stable_sort(pieces.begin(), pieces.end(),
                     [](const CutPiece& a, const CutPiece& b) { return a.Side < b.Side; });
    for (CutPiece& piece : pieces)
    {
      result.Pieces.push_back(std::move(piece));
    }
  }
  if (!reached)
  {
    throw InputError(surfaceName + " misses the model: it crosses none of its surfaces");
  }
  return result;
}
}
