// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgKnifePieces.h"

#include "pvgPolyDataMesh.h"

#include "vtkCellData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace pvg
{
void KnifePiecesToPolyData(const KnifeOutcome& outcome, bool kept, vtkPolyData* output)
{
  pvg::IndexedMesh all;
  std::vector<int> ids;
  std::vector<std::array<float, 3>> pointColours, cellColours;
  bool coloured = false;
  for (const pvg::KnifePiece& piece : outcome.Pieces)
  {
    coloured = coloured || (piece.Kept == kept && !piece.PointColours.empty());
  }
  for (std::size_t p = 0; p < outcome.Pieces.size(); ++p)
  {
    const pvg::KnifePiece& piece = outcome.Pieces[p];
    if (piece.Kept != kept)
    {
      continue;
    }
    const int offset = static_cast<int>(all.Points.size());
    all.Points.insert(all.Points.end(), piece.Mesh.Points.begin(), piece.Mesh.Points.end());
    for (std::size_t t = 0; t < piece.Mesh.Triangles.size(); ++t)
    {
      const auto& tri = piece.Mesh.Triangles[t];
      all.Triangles.push_back({ tri[0] + offset, tri[1] + offset, tri[2] + offset });
      all.Patches.push_back(piece.Mesh.Patches.empty() ? pvg::SurfacePatch : piece.Mesh.Patches[t]);
      ids.push_back(static_cast<int>(p));
    }
    if (coloured)
    {
      // A piece without textured caps (none is made so today) gets the knife's green.
      const std::array<float, 3> green{ 0.55f, 0.75f, 0.35f };
      const bool has = piece.PointColours.size() == piece.Mesh.Points.size() &&
        piece.CellColours.size() == piece.Mesh.Triangles.size();
      for (std::size_t i = 0; i < piece.Mesh.Points.size(); ++i)
      {
        pointColours.push_back(has ? piece.PointColours[i] : green);
      }
      for (std::size_t t = 0; t < piece.Mesh.Triangles.size(); ++t)
      {
        cellColours.push_back(has ? piece.CellColours[t] : green);
      }
    }
  }
  pvg::IndexedMeshToPolyData(all, output);
  vtkNew<vtkIntArray> pieceIds;
  pieceIds->SetName(pvg::arrays::PieceId);
  pieceIds->SetNumberOfValues(static_cast<vtkIdType>(ids.size()));
  std::copy(ids.begin(), ids.end(), pieceIds->GetPointer(0));
  output->GetCellData()->AddArray(pieceIds);
  if (coloured)
  {
    // Textured caps: unsigned char RGB, the active scalars (so .ply files carry them too).
    auto toArray = [](const std::vector<std::array<float, 3>>& colours) {
      vtkNew<vtkUnsignedCharArray> array;
      array->SetName(pvg::arrays::Colour);
      array->SetNumberOfComponents(3);
      array->SetNumberOfTuples(static_cast<vtkIdType>(colours.size()));
      for (std::size_t i = 0; i < colours.size(); ++i)
      {
        for (int k = 0; k < 3; ++k)
        {
          const float c = std::clamp(colours[i][k], 0.0f, 1.0f);
          array->SetValue(static_cast<vtkIdType>(3 * i + k),
                          static_cast<unsigned char>(std::lround(255.0f * c)));
        }
      }
      return vtkSmartPointer<vtkUnsignedCharArray>(array.GetPointer());
    };
    output->GetPointData()->SetScalars(toArray(pointColours));
    output->GetCellData()->SetScalars(toArray(cellColours));
  }
}
}
