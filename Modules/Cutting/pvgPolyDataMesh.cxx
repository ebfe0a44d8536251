// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkPolyData <-> the cutting cores' meshes (see pvgPolyDataMesh.h).
#include "pvgPolyDataMesh.h"

#include "pvgError.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSignedCharArray.h"
#include "vtkUnsignedCharArray.h"

namespace pvg
{
IndexedMesh IndexedMeshFromPolyData(vtkPolyData* data, const std::string& name)
{
  if (!data || data->GetNumberOfPolys() == 0)
  {
    throw InputError(name + ": the mesh has no triangles");
  }
  if (data->GetNumberOfVerts() || data->GetNumberOfLines() || data->GetNumberOfStrips())
  {
    throw InputError(name +
                     ": the mesh has vertices, lines or strips; a solid is made of "
                     "triangles only");
  }
  IndexedMesh mesh;
  const vtkIdType numberOfPoints = data->GetNumberOfPoints();
  mesh.Points.resize(numberOfPoints);
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    data->GetPoint(i, mesh.Points[i].data());
  }
  vtkDataArray* caps = data->GetCellData()->GetArray(arrays::Cap);
  vtkCellArray* polys = data->GetPolys();
  mesh.Triangles.reserve(polys->GetNumberOfCells());
  vtkNew<vtkIdList> ids;
  vtkIdType cell = 0;
  for (polys->InitTraversal(); polys->GetNextCell(ids); ++cell)
  {
    if (ids->GetNumberOfIds() != 3)
    {
      throw InputError(name + ": cell " + std::to_string(cell) + " has " +
                       std::to_string(ids->GetNumberOfIds()) +
                       " points; a solid is made of triangles (run vtkTriangleFilter first)");
    }
    mesh.Triangles.push_back({ static_cast<int>(ids->GetId(0)), static_cast<int>(ids->GetId(1)),
                               static_cast<int>(ids->GetId(2)) });
    if (caps)
    {
      mesh.Patches.push_back(caps->GetComponent(cell, 0) != 0 ? CapPatch : SurfacePatch);
    }
  }
  return mesh;
}

void IndexedMeshToPolyData(const IndexedMesh& mesh, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.Points.size()));
  for (std::size_t i = 0; i < mesh.Points.size(); ++i)
  {
    points->SetPoint(static_cast<vtkIdType>(i), mesh.Points[i].data());
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(static_cast<vtkIdType>(mesh.Triangles.size()),
                       static_cast<vtkIdType>(3 * mesh.Triangles.size()));
  vtkNew<vtkUnsignedCharArray> caps;
  caps->SetName(arrays::Cap);
  caps->SetNumberOfValues(static_cast<vtkIdType>(mesh.Triangles.size()));
  for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    const vtkIdType ids[3] = { mesh.Triangles[t][0], mesh.Triangles[t][1], mesh.Triangles[t][2] };
    polys->InsertNextCell(3, ids);
    caps->SetValue(static_cast<vtkIdType>(t),
                   !mesh.Patches.empty() && mesh.Patches[t] == CapPatch ? 1 : 0);
  }
  output->Initialize();
  output->SetPoints(points);
  output->SetPolys(polys);
  output->GetCellData()->AddArray(caps);
}

void CutResultToPolyData(const CutResult& result, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIntArray> pieceIds, sources;
  vtkNew<vtkUnsignedCharArray> caps;
  vtkNew<vtkSignedCharArray> sides;
  pieceIds->SetName(arrays::PieceId);
  caps->SetName(arrays::Cap);
  sides->SetName(arrays::Side);
  sources->SetName(arrays::Source);
  vtkNew<vtkDoubleArray> pieceVolumes, sourceVolumes;
  vtkNew<vtkIntArray> pieceSides, pieceSources;
  pieceVolumes->SetName(arrays::PieceVolume);
  pieceSides->SetName(arrays::PieceSide);
  pieceSources->SetName(arrays::PieceSource);
  sourceVolumes->SetName(arrays::SourceVolume);
  for (std::size_t p = 0; p < result.Pieces.size(); ++p)
  {
    const CutPiece& piece = result.Pieces[p];
    const IndexedMesh mesh = piece.Solid.ToIndexedMesh();
    const vtkIdType offset = points->GetNumberOfPoints();
    for (const Vec3& x : mesh.Points)
    {
      points->InsertNextPoint(x.data());
    }
    for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
    {
      const vtkIdType ids[3] = { offset + mesh.Triangles[t][0], offset + mesh.Triangles[t][1],
                                 offset + mesh.Triangles[t][2] };
      polys->InsertNextCell(3, ids);
      pieceIds->InsertNextValue(static_cast<int>(p));
      caps->InsertNextValue(mesh.Patches[t] == CapPatch ? 1 : 0);
      sides->InsertNextValue(static_cast<signed char>(piece.Side));
      sources->InsertNextValue(static_cast<int>(piece.Source));
    }
    pieceVolumes->InsertNextValue(piece.Volume);
    pieceSides->InsertNextValue(piece.Side);
    pieceSources->InsertNextValue(static_cast<int>(piece.Source));
  }
  for (double v : result.SourceVolumes)
  {
    sourceVolumes->InsertNextValue(v);
  }
  output->Initialize();
  output->SetPoints(points);
  output->SetPolys(polys);
  output->GetCellData()->AddArray(pieceIds);
  output->GetCellData()->AddArray(caps);
  output->GetCellData()->AddArray(sides);
  output->GetCellData()->AddArray(sources);
  output->GetFieldData()->AddArray(pieceVolumes);
  output->GetFieldData()->AddArray(pieceSides);
  output->GetFieldData()->AddArray(pieceSources);
  output->GetFieldData()->AddArray(sourceVolumes);
}
}
