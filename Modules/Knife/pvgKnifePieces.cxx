// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgKnifePieces.h"

#include "pvgPolyDataMesh.h"

#include "vtkCellData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <vector>

namespace pvg
{
void KnifePiecesToPolyData(const KnifeOutcome& outcome, bool kept, vtkPolyData* output)
{
  pvg::IndexedMesh all;
  std::vector<int> ids;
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
  }
  pvg::IndexedMeshToPolyData(all, output);
  vtkNew<vtkIntArray> pieceIds;
  pieceIds->SetName(pvg::arrays::PieceId);
  pieceIds->SetNumberOfValues(static_cast<vtkIdType>(ids.size()));
  std::copy(ids.begin(), ids.end(), pieceIds->GetPointer(0));
  output->GetCellData()->AddArray(pieceIds);
}
}
