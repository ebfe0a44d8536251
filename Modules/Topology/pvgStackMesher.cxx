// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgStackMesher.h"

#include "pvgMeshSelfIntersection.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <sstream>

namespace pvg
{
namespace
{
/// A loop of mesh vertices at one height (the material on its left).
struct Loop
{
  VertexLoop Vertices;
  double Height = 0.0;
};

class InterspaceMesher
{
public:
  InterspaceMesher(TriangleMesh& mesh, const std::vector<std::vector<VertexLoop>>& loops)
    : Mesh(mesh)
    , Loops(loops)
  {
  }

  void Mesh1(const ContourStack& stack, std::size_t s, const TopologyCandidate& candidate)
  {
    const double z0 = stack.Slices[s].Z, z1 = stack.Slices[s + 1].Z;
    const ContourTree lowerTree = ContourTree::FromContours(stack.Slices[s].Contours);
    const ContourTree upperTree = ContourTree::FromContours(stack.Slices[s + 1].Contours);
    this->Cones(stack.Slices[s], lowerTree, this->Loops[s], candidate.Lower, z0, 0.5 * (z1 - z0));
    this->Cones(stack.Slices[s + 1], upperTree, this->Loops[s + 1], candidate.Upper, z1,
                -0.5 * (z1 - z0));
    for (std::size_t i = 0; i < candidate.Lower.Nodes.size(); ++i)
    {
      const int j = candidate.Correspondence[i];
      const ContourMask lowerMask = candidate.Lower.Nodes[i], upperMask = candidate.Upper.Nodes[j];
      std::vector<MorseOperator> lowerOps, upperOps;
      for (const MorseOperator& op : candidate.Lower.Operators)
      {
        if (op.Type != MorseOperatorType::E0 && (op.First & lowerMask) == op.First)
        {
          lowerOps.push_back(op);
        }
      }
      for (const MorseOperator& op : candidate.Upper.Operators)
      {
        if (op.Type != MorseOperatorType::E0 && (op.First & upperMask) == op.First)
        {
          upperOps.push_back(op);
        }
      }
      // Saddles of this component in order, the lower slice's first; each rises above the
      // last (or its slice) by at most its even share of the height (Merge).
      const double step = (z1 - z0) / double(lowerOps.size() + upperOps.size() + 1);
      const Loop lowerLoop =
        this->Join(stack.Slices[s], this->Loops[s], lowerOps, lowerMask, z0, step);
      const Loop upperLoop =
        this->Join(stack.Slices[s + 1], this->Loops[s + 1], upperOps, upperMask, z1, -step);
      TileMinimumArea(this->Mesh, lowerLoop.Vertices, upperLoop.Vertices);
    }
  }

  /// Cones for the vanishing contours of one side; `reach` is signed (towards the other slice).
  void Cones(const ContourSlice& slice, const ContourTree& tree,
             const std::vector<VertexLoop>& loops, const TreeTransformation& t, double z,
             double reach)
  {
    for (const MorseOperator& op : t.Operators)
    {
      if (op.Type != MorseOperatorType::E0)
      {
        continue;
      }
      const int c = __builtin_ctzll(op.First);
      int removedAncestors = 0;
      for (int p = tree.Parent[c]; p >= 0; p = tree.Parent[p])
      {
        removedAncestors += (t.Removed >> p & 1) ? 1 : 0;
      }
      const Point2 centre = AreaCentroid(slice.Contours[c]);
      TileCap(this->Mesh, loops[c],
              { centre[0], centre[1], z + reach * std::pow(0.6, removedAncestors) }, reach > 0.0);
    }
  }

  /// Applies the e1 operators of one component from one side; returns the joined loop.
  Loop Join(const ContourSlice& slice, const std::vector<VertexLoop>& loops,
            const std::vector<MorseOperator>& ops, ContourMask nodeMask, double z, double step)
  {
    std::map<ContourMask, Loop> current;
    for (int c = 0; c < int(slice.Contours.size()); ++c)
    {
      if (nodeMask >> c & 1)
      {
        current[ContourMask(1) << c] = Loop{ loops[c], z };
      }
    }
    double reached = z; // the height of the last joined loop's necks
    for (std::size_t e = 0; e < ops.size(); ++e)
    {
      const Loop x = current.at(ops[e].First);
      const Loop y = current.at(ops[e].Second);
      current.erase(ops[e].First);
      current.erase(ops[e].Second);
      const Loop joined = this->Merge(x, y, reached, step);
      reached = joined.Height;
      current[ops[e].First | ops[e].Second] = joined;
    }
    return current.at(nodeMask);
  }

  /// One e1 (section 5.4.1) without walls or folds: the saddle S sits at the centre of the
  /// bridge (the closest pair of vertices x[kx], y[ky]) at height h; the joined loop keeps
  /// every vertex of x and y where they are and crosses the bridge twice, through neck
  /// vertices N1 and N2 either side of S, a step `delta` further from the slice:
  ///   x[kx+1] .. x[kx], N1, y[ky+1] .. y[ky], N2.
  /// The crotch is the fan of six triangles around S, whose link x[kx+1], x[kx], N1, y[ky+1],
  /// y[ky], N2 winds once around S in the plane and alternates up and down in height: a
  /// saddle, with no triangle folded back. The two edges (x[kx], x[kx+1]) and (y[ky], y[ky+1])
  /// belong to the crotch, the joined loop's to the tiling that follows.
  /// `base` is the height it starts from (the slice's, or the last joined loop's), `share`
  /// (signed, towards the other slice) its even share of the interspace's height: the saddle
  /// rises 0.3 |share| above `base` (FlatCrotches: min(|share|, a tenth of the bridge)), the
  /// necks three tenths of that again. Near the slice the joined loop stays nearly in its
  /// plane, so the minimum-area tiling sees the contours' shapes rather than their necks; with
  /// the full share (tried on Data/Contours) the tiles between two joined loops ran through the
  /// necks and crossed. A flat crotch (slope at most 0.2 from the contours to the saddle) lets
  /// tiles that leave the joined loop towards a contour far aside pass above it; but two flat
  /// crotches on either side of one slice (a handle) fold onto each other, so it is the
  /// fallback (MeshInterspace).
  Loop Merge(const Loop& x, const Loop& y, double base, double share)
  {
    const bool up = share > 0.0;
    int kx = 0, ky = 0;
    double best = -1.0;
    for (std::size_t i = 0; i < x.Vertices.size(); ++i)
    {
      for (std::size_t j = 0; j < y.Vertices.size(); ++j)
      {
        const auto& p = this->Mesh.Points[x.Vertices[i]];
        const auto& q = this->Mesh.Points[y.Vertices[j]];
        const double d = std::hypot(p[0] - q[0], p[1] - q[1]);
        if (best < 0.0 || d < best)
        {
          best = d;
          kx = int(i);
          ky = int(j);
        }
      }
    }
    const std::size_t nx = x.Vertices.size(), ny = y.Vertices.size();
    const int x0 = x.Vertices[kx], x1 = x.Vertices[(kx + 1) % nx];
    const int y0 = y.Vertices[ky], y1 = y.Vertices[(ky + 1) % ny];
    const auto px = this->Mesh.Points[x0];
    const auto py = this->Mesh.Points[y0];
    const double cx = 0.5 * (px[0] + py[0]), cy = 0.5 * (px[1] + py[1]);
    const double rise = (this->FlatCrotches ? std::min(std::abs(share), 0.1 * std::max(best, 1e-6))
                                            : 0.3 * std::abs(share)) *
      (up ? 1.0 : -1.0);
    const double h = base + rise, delta = 0.3 * rise;
    const int saddle = this->Mesh.AddPoint(cx, cy, h);
    // A neck vertex: from the bridge centre towards the midpoint of the two vertices it joins,
    // at most a quarter of the bridge away (so the joined loop stays simple in the plane).
    auto neck = [&](int a, int b) {
      const auto& pa = this->Mesh.Points[a];
      const auto& pb = this->Mesh.Points[b];
      double dx = 0.5 * (pa[0] + pb[0]) - cx, dy = 0.5 * (pa[1] + pb[1]) - cy;
      const double length = std::hypot(dx, dy);
      const double shift = std::min(0.25 * std::max(best, 1e-6), length);
      if (length > 0.0)
      {
        dx *= shift / length;
        dy *= shift / length;
      }
      return this->Mesh.AddPoint(cx + dx, cy + dy, h + delta);
    };
    const int n1 = neck(x0, y1), n2 = neck(y0, x1);
    VertexLoop joined;
    for (std::size_t i = 0; i < nx; ++i)
    {
      joined.push_back(x.Vertices[(std::size_t(kx) + 1 + i) % nx]);
    }
    joined.push_back(n1);
    for (std::size_t j = 0; j < ny; ++j)
    {
      joined.push_back(y.Vertices[(std::size_t(ky) + 1 + j) % ny]);
    }
    joined.push_back(n2);
    // The crotch, oriented like the strips: going up, it uses the edges of x and y forwards (as
    // every strip of this interspace does with its lower loop) and the joined loop's backwards
    // (the tiling that follows uses them forwards); going down, every triangle reversed.
    const std::array<std::array<int, 3>, 6> crotch{ { { x0, x1, saddle },
                                                      { n1, x0, saddle },
                                                      { y1, n1, saddle },
                                                      { y0, y1, saddle },
                                                      { n2, y0, saddle },
                                                      { x1, n2, saddle } } };
    for (const auto& t : crotch)
    {
      if (up)
      {
        this->Mesh.Triangles.push_back(t);
      }
      else
      {
        this->Mesh.Triangles.push_back({ t[1], t[0], t[2] });
      }
    }
    return Loop{ joined, h + delta };
  }

  bool FlatCrotches = false;

private:
  TriangleMesh& Mesh;
  const std::vector<std::vector<VertexLoop>>& Loops;
};
}

TriangleMesh MeshContourStack(const ContourStack& stack,
                              const std::vector<TopologyCandidate>& chosen,
                              const StackMeshOptions& options)
{
  TriangleMesh mesh;
  const std::size_t slices = stack.Slices.size();
  // Every contour's vertices once, oriented with the material on the left (depth parity).
  std::vector<std::vector<VertexLoop>> loops(slices);
  std::vector<ContourTree> trees;
  for (std::size_t s = 0; s < slices; ++s)
  {
    const ContourSlice& slice = stack.Slices[s];
    trees.push_back(ContourTree::FromContours(slice.Contours));
    for (std::size_t c = 0; c < slice.Contours.size(); ++c)
    {
      VertexLoop loop;
      for (const Point2& p : slice.Contours[c])
      {
        loop.push_back(mesh.AddPoint(p[0], p[1], slice.Z));
      }
      const bool material = trees[s].Depth(int(c)) % 2 == 1;
      if ((SignedArea(slice.Contours[c]) > 0.0) != material)
      {
        std::reverse(loop.begin(), loop.end());
      }
      loops[s].push_back(loop);
    }
  }
  if (slices == 0)
  {
    return mesh;
  }
  InterspaceMesher mesher(mesh, loops);
  if (options.InterspaceChecks)
  {
    options.InterspaceChecks->clear();
  }
  for (std::size_t s = 0; s + 1 < slices && s < chosen.size(); ++s)
  {
    // An interspace with saddles whose tiles cross its crotches (CGAL, on this interspace's
    // triangles alone) is meshed again with flat crotches.
    const std::size_t points = mesh.Points.size(), triangles = mesh.Triangles.size();
    const int decided = options.FlatCrotches && s < options.FlatCrotches->size()
      ? (*options.FlatCrotches)[s]
      : -1;
    mesher.FlatCrotches = decided == 1;
    mesher.Mesh1(stack, s, chosen[s]);
    bool saddles = false;
    for (const TreeTransformation* t : { &chosen[s].Lower, &chosen[s].Upper })
    {
      for (const MorseOperator& op : t->Operators)
      {
        saddles = saddles || op.Type != MorseOperatorType::E0;
      }
    }
    int checked = -1;
    if (saddles && decided < 0)
    {
      // This interspace's triangles over the vertices they use (not the whole stack's).
      TriangleMesh part;
      std::map<int, int> used;
      for (std::size_t t = triangles; t < mesh.Triangles.size(); ++t)
      {
        std::array<int, 3> tri{};
        for (int k = 0; k < 3; ++k)
        {
          const int v = mesh.Triangles[t][std::size_t(k)];
          const auto found = used.find(v);
          if (found == used.end())
          {
            const auto& p = mesh.Points[std::size_t(v)];
            tri[std::size_t(k)] = used[v] = part.AddPoint(p[0], p[1], p[2]);
          }
          else
          {
            tri[std::size_t(k)] = found->second;
          }
        }
        part.Triangles.push_back(tri);
      }
      if (DoesSelfIntersect(part))
      {
        mesh.Points.resize(points);
        mesh.Triangles.resize(triangles);
        mesher.FlatCrotches = true;
        mesher.Mesh1(stack, s, chosen[s]);
        checked = 1;
      }
      else
      {
        checked = 0;
      }
    }
    if (options.InterspaceChecks)
    {
      options.InterspaceChecks->push_back(checked);
    }
  }
  // Caps: every contour of the first and last slices vanishes in a cone.
  auto capHeight = [&](std::size_t s, std::size_t neighbour) {
    if (options.CapHeight > 0.0)
    {
      return options.CapHeight;
    }
    if (slices > 1)
    {
      return 0.5 * std::abs(stack.Slices[neighbour].Z - stack.Slices[s].Z);
    }
    double radius = 0.0;
    for (const Polygon2& c : stack.Slices[s].Contours)
    {
      radius = std::max(radius, std::sqrt(std::abs(SignedArea(c)) / 3.141592653589793));
    }
    return std::max(radius, 1e-3);
  };
  auto cap = [&](std::size_t s, double reach) {
    for (std::size_t c = 0; c < stack.Slices[s].Contours.size(); ++c)
    {
      const Point2 centre = AreaCentroid(stack.Slices[s].Contours[c]);
      const int depth = trees[s].Depth(int(c));
      TileCap(mesh, loops[s][c],
              { centre[0], centre[1], stack.Slices[s].Z + reach * std::pow(0.6, depth - 1) },
              reach > 0.0);
    }
  };
  if (options.Caps)
  {
    cap(0, -capHeight(0, std::min<std::size_t>(1, slices - 1)));
    cap(slices - 1, capHeight(slices - 1, slices >= 2 ? slices - 2 : 0));
  }
  return mesh;
}

int ExpectedEulerCharacteristic(const ContourStack& stack,
                                const std::vector<TopologyCandidate>& chosen)
{
  if (stack.Slices.empty())
  {
    return 0;
  }
  int chi = int(stack.Slices.front().Contours.size() + stack.Slices.back().Contours.size());
  for (const TopologyCandidate& candidate : chosen)
  {
    for (const TreeTransformation* t : { &candidate.Lower, &candidate.Upper })
    {
      for (const MorseOperator& op : t->Operators)
      {
        chi += op.Type == MorseOperatorType::E0 ? 1 : -1;
      }
    }
  }
  return chi;
}

MeshCheck CheckMesh(const TriangleMesh& mesh)
{
  MeshCheck check;
  std::map<std::pair<int, int>, int> directed;
  std::vector<std::vector<int>> incident(mesh.Points.size());
  for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    const auto& tri = mesh.Triangles[t];
    for (int k = 0; k < 3; ++k)
    {
      ++directed[{ tri[k], tri[(k + 1) % 3] }];
      incident[tri[k]].push_back(int(t));
    }
  }
  check.Closed = check.Oriented = true;
  std::set<std::pair<int, int>> undirected;
  for (const auto& entry : directed)
  {
    const auto reverse = directed.find({ entry.first.second, entry.first.first });
    const int back = reverse == directed.end() ? 0 : reverse->second;
    if (entry.second + back != 2)
    {
      check.Closed = false;
    }
    if (entry.second != 1 || back != 1)
    {
      check.Oriented = false;
    }
    undirected.insert({ std::min(entry.first.first, entry.first.second),
                        std::max(entry.first.first, entry.first.second) });
  }
  // Each vertex: its triangles form one fan (connected through shared edges at the vertex).
  check.Manifold = check.Closed;
  int used = 0;
  for (std::size_t v = 0; v < incident.size() && check.Manifold; ++v)
  {
    const auto& tris = incident[v];
    if (tris.empty())
    {
      continue;
    }
    ++used;
    std::vector<int> group(tris.size());
    for (std::size_t i = 0; i < group.size(); ++i)
    {
      group[i] = int(i);
    }
    std::function<int(int)> find = [&](int i) {
      return group[i] == i ? i : group[i] = find(group[i]);
    };
    for (std::size_t a = 0; a < tris.size(); ++a)
    {
      for (std::size_t b = a + 1; b < tris.size(); ++b)
      {
        int shared = 0;
        for (int p : mesh.Triangles[tris[a]])
        {
          for (int q : mesh.Triangles[tris[b]])
          {
            shared += (p == q && p != int(v)) ? 1 : 0;
          }
        }
        if (shared > 0)
        {
          group[find(int(a))] = find(int(b));
        }
      }
    }
    for (std::size_t i = 0; i < tris.size(); ++i)
    {
      if (find(int(i)) != find(0))
      {
        check.Manifold = false;
      }
    }
  }
  // Components by union-find over triangles' vertices.
  std::vector<int> root(mesh.Points.size());
  for (std::size_t i = 0; i < root.size(); ++i)
  {
    root[i] = int(i);
  }
  std::function<int(int)> find = [&](int i) { return root[i] == i ? i : root[i] = find(root[i]); };
  for (const auto& tri : mesh.Triangles)
  {
    root[find(tri[0])] = find(tri[1]);
    root[find(tri[1])] = find(tri[2]);
  }
  std::set<int> components;
  for (std::size_t v = 0; v < incident.size(); ++v)
  {
    if (!incident[v].empty())
    {
      components.insert(find(int(v)));
    }
  }
  check.Components = int(components.size());
  check.Vertices = used;
  check.Edges = int(undirected.size());
  check.Faces = int(mesh.Triangles.size());
  check.EulerCharacteristic = check.Vertices - check.Edges + check.Faces;
  return check;
}
}

#include "pvgError.h"
#include "pvgMeshSubdivision.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

namespace pvg
{
void TriangleMeshToPolyData(const TriangleMesh& mesh, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(vtkIdType(mesh.Points.size()));
  for (std::size_t i = 0; i < mesh.Points.size(); ++i)
  {
    points->SetPoint(vtkIdType(i), mesh.Points[i].data());
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& t : mesh.Triangles)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  output->Initialize();
  output->SetPoints(points);
  output->SetPolys(polys);
}

std::vector<std::array<int, 2>> StackContourEdges(const ContourStack& stack)
{
  std::vector<std::array<int, 2>> edges;
  int base = 0;
  for (const ContourSlice& slice : stack.Slices)
  {
    for (const Polygon2& contour : slice.Contours)
    {
      const int n = int(contour.size());
      for (int i = 0; i < n; ++i)
      {
        edges.push_back({ base + i, base + (i + 1) % n });
      }
      base += n;
    }
  }
  return edges;
}

TriangleMesh PolyDataToTriangleMesh(vtkPolyData* input)
{
  TriangleMesh mesh;
  mesh.Points.resize(std::size_t(input->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    input->GetPoint(i, mesh.Points[std::size_t(i)].data());
  }
  vtkIdType npts;
  const vtkIdType* ids;
  vtkCellArray* polys = input->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
  {
    for (vtkIdType k = 1; k + 1 < npts; ++k) // fans, for polygons
    {
      mesh.Triangles.push_back({ int(ids[0]), int(ids[k]), int(ids[k + 1]) });
    }
  }
  return mesh;
}

void CheckSubdivisions(int subdivisions, double triangles)
{
  if (subdivisions > MaximumSubdivisions)
  {
    throw InputError("at most " + std::to_string(MaximumSubdivisions) +
                     " subdivision levels, not " + std::to_string(subdivisions) +
                     " (each level makes four times the triangles)");
  }
  const double result = triangles * std::pow(4.0, std::max(subdivisions, 0));
  if (result > MaximumSmoothedTriangles)
  {
    std::ostringstream text;
    text << subdivisions << " subdivision levels would make " << result << " triangles from "
         << triangles << "; at most " << MaximumSmoothedTriangles << " (use fewer levels)";
    throw InputError(text.str());
  }
}

void SmoothStackMesh(vtkPolyData* mesh, StackSmoothing smoothing, int subdivisions,
                     const std::vector<std::array<int, 2>>& contourEdges, vtkPolyData* output)
{
  if (smoothing == StackSmoothing::None || subdivisions <= 0)
  {
    output->DeepCopy(mesh);
    return;
  }
  CheckSubdivisions(subdivisions, double(mesh->GetNumberOfPolys()));
  // Not VTK's subdivision filters: they overrun fixed stencils at vertices of valence >= 256
  // (a cone cap on a long contour) and abort (pvgMeshSubdivision.h).
  const TriangleMesh initial = PolyDataToTriangleMesh(mesh);
  if (smoothing == StackSmoothing::Loop)
  {
    TriangleMeshToPolyData(LoopSubdivide(initial, subdivisions, contourEdges), output);
    return;
  }
  TriangleMeshToPolyData(ButterflySubdivide(initial, subdivisions, contourEdges), output);
}
}
