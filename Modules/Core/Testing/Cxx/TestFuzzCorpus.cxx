// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Every input of the readers' fuzz corpora (Testing/Fuzz/corpus/volume-*, mesh-*) read by the
// normal build: each either reads into a consistent data set or is refused with pvg::Error.
// The corpora hold the seeds and every input a campaign stopped on once fixed, so this is the
// regression test of all reader findings together (under Utilities/test.sh --sanitize it also
// catches the out-of-bounds reads that the normal build survives).
#include "pvgError.h"
#include "pvgMeshIO.h"
#include "pvgVolumeIO.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace
{
std::vector<fs::path> CorpusFiles(const std::string& prefix)
{
  std::vector<fs::path> files;
  for (const auto& folder : fs::directory_iterator(PVG_FUZZ_CORPUS_DIR))
  {
    if (folder.is_directory() && folder.path().filename().string().rfind(prefix, 0) == 0)
    {
      for (const auto& file : fs::directory_iterator(folder.path()))
      {
        files.push_back(file.path());
      }
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

bool CellsNameTheirPoints(vtkCellArray* cells, vtkIdType points)
{
  auto it = vtk::TakeSmartPointer(cells->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    if (std::any_of(ids, ids + n, [points](vtkIdType id) { return id < 0 || id >= points; }))
    {
      return false;
    }
  }
  return true;
}
}

TEST(FuzzCorpus, EveryVolumeInputReadsConsistentlyOrIsRefused)
{
  const auto files = CorpusFiles("volume-");
  ASSERT_GE(files.size(), 10u) << "the volume corpora are missing from " << PVG_FUZZ_CORPUS_DIR;
  int read = 0;
  for (const auto& file : files)
  {
    SCOPED_TRACE(file.string());
    try
    {
      const auto volume = pvg::ReadVolume(file.string());
      ASSERT_NE(volume, nullptr);
      vtkDataArray* scalars = volume->GetPointData()->GetScalars();
      ASSERT_NE(scalars, nullptr);
      EXPECT_EQ(scalars->GetNumberOfTuples(), volume->GetNumberOfPoints());
      EXPECT_GT(volume->GetNumberOfPoints(), 0);
      ++read;
    }
    catch (const pvg::Error& error)
    {
      const std::string message = error.what();
      EXPECT_FALSE(message.empty());
      EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
    }
  }
  EXPECT_GT(read, 0) << "the seeds (valid volumes) must read";
}

TEST(FuzzCorpus, EveryMeshInputReadsConsistentlyOrIsRefused)
{
  const auto files = CorpusFiles("mesh-");
  ASSERT_GE(files.size(), 10u) << "the mesh corpora are missing from " << PVG_FUZZ_CORPUS_DIR;
  int read = 0;
  for (const auto& file : files)
  {
    SCOPED_TRACE(file.string());
    try
    {
      const auto mesh = pvg::ReadMesh(file.string());
      ASSERT_NE(mesh, nullptr);
      const vtkIdType points = mesh->GetNumberOfPoints();
      EXPECT_TRUE(CellsNameTheirPoints(mesh->GetPolys(), points));
      EXPECT_TRUE(CellsNameTheirPoints(mesh->GetLines(), points));
      EXPECT_TRUE(CellsNameTheirPoints(mesh->GetVerts(), points));
      ++read;
    }
    catch (const pvg::Error& error)
    {
      const std::string message = error.what();
      EXPECT_FALSE(message.empty());
      EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
    }
  }
  EXPECT_GT(read, 0) << "the seeds (valid meshes) must read";
}
