// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// VTK's error convention through pvg::RunRequest / pvg::FailRequest: a PVG filter that fails
// raises ErrorEvent with its one-line message, keeps GetErrorMessage(), empties its output and
// returns 0 from RequestData, so the executive does not execute what lies downstream.
#include "pvgError.h"
#include "pvgFilterError.h"
#include "pvgMeshIO.h"
#include "vtkPVGMeshReader.h"
#include "vtkPVGMeshWriter.h"
#include "vtkPVGStrokeSweep.h"

#include <vtkExecutive.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkPolyDataAlgorithm.h>
#include <vtkStructuredGrid.h>
#include <vtkStructuredGridAlgorithm.h>

#include "pvgCoreTestSupport.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace
{
// A downstream filter that counts its RequestData calls and passes its input through.
template<typename Base, typename Data>
class Counting : public Base
{
public:
  int Calls = 0;

protected:
  int RequestData(vtkInformation*, vtkInformationVector** in, vtkInformationVector* out) override
  {
    ++this->Calls;
    Data::GetData(out, 0)->ShallowCopy(Data::GetData(in[0], 0));
    return 1;
  }
};

class CountingPolyData : public Counting<vtkPolyDataAlgorithm, vtkPolyData>
{
public:
  static CountingPolyData* New();
  vtkTypeMacro(CountingPolyData, vtkPolyDataAlgorithm);
};
vtkStandardNewMacro(CountingPolyData);

class CountingGrid : public Counting<vtkStructuredGridAlgorithm, vtkStructuredGrid>
{
public:
  static CountingGrid* New();
  vtkTypeMacro(CountingGrid, vtkStructuredGridAlgorithm);
};
vtkStandardNewMacro(CountingGrid);

std::string MissingMesh()
{
  return (pvg::testing::TestFolder("FilterError") / "no-such-mesh.vtp").string();
}
}

TEST(FilterError, FailedReaderStopsTheFilterDownstream)
{
  vtkNew<vtkPVGMeshReader> reader;
  const std::string path = MissingMesh();
  reader->SetFileName(path.c_str());
  vtkNew<CountingPolyData> downstream;
  downstream->SetInputConnection(reader->GetOutputPort());
  pvg::FilterErrorObserver errors(reader); // and its executive
  EXPECT_EQ(downstream->GetExecutive()->Update(), 0) << "the request should fail";
  EXPECT_EQ(downstream->Calls, 0) << "the executive ran a filter downstream of a failed one";
  ASSERT_TRUE(errors.HasError());
  EXPECT_EQ(errors.Message(), reader->GetErrorMessage());
  pvg::testing::ExpectOneLineNaming(reader->GetErrorMessage(), path);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
  // Updated again with nothing changed: the reader runs and fails again, downstream still not.
  errors.Clear();
  EXPECT_EQ(downstream->GetExecutive()->Update(), 0);
  EXPECT_TRUE(errors.HasError());
  EXPECT_EQ(downstream->Calls, 0);
}

TEST(FilterError, DownstreamRunsOnceTheUpstreamIsFixed)
{
  vtkNew<vtkPVGMeshReader> reader;
  const std::string path = MissingMesh();
  reader->SetFileName(path.c_str());
  vtkNew<CountingPolyData> downstream;
  downstream->SetInputConnection(reader->GetOutputPort());
  pvg::FilterErrorObserver errors(reader);
  downstream->Update();
  ASSERT_TRUE(errors.HasError());
  EXPECT_EQ(downstream->Calls, 0);

  // Write a real mesh there: the reader is modified, runs again, and the downstream runs.
  vtkNew<vtkPolyData> triangle;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(0, 1, 0);
  vtkNew<vtkCellArray> polys;
  const vtkIdType ids[3] = { 0, 1, 2 };
  polys->InsertNextCell(3, ids);
  triangle->SetPoints(points);
  triangle->SetPolys(polys);
  pvg::WriteMesh(path, triangle);
  errors.Clear();
  reader->Modified();
  EXPECT_EQ(downstream->GetExecutive()->Update(), 1);
  EXPECT_FALSE(errors.HasError()) << errors.Message();
  EXPECT_STREQ(reader->GetErrorMessage(), "");
  EXPECT_EQ(downstream->Calls, 1);
  EXPECT_EQ(downstream->GetOutput()->GetNumberOfPoints(), 3);
}

TEST(FilterError, SweepWithoutStrokeStopsThePipeline)
{
  vtkNew<vtkImageData> volume;
  volume->SetDimensions(4, 4, 4);
  volume->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  vtkNew<vtkPVGStrokeSweep> sweep; // no stroke: a core failure
  sweep->SetInputData(volume);
  vtkNew<CountingGrid> downstream;
  downstream->SetInputConnection(sweep->GetOutputPort());
  pvg::FilterErrorObserver errors(sweep);
  downstream->Update();
  EXPECT_EQ(downstream->Calls, 0);
  ASSERT_TRUE(errors.HasError());
  EXPECT_EQ(errors.Message(), "no stroke is set");
  EXPECT_STREQ(sweep->GetErrorMessage(), "no stroke is set");
  EXPECT_THROW(errors.ThrowIfError("sweep"), pvg::InputError);
}

TEST(FilterError, WriterDownstreamOfAFailureWritesNothingAndSaysWhy)
{
  vtkNew<vtkPVGMeshReader> reader;
  const std::string path = MissingMesh();
  reader->SetFileName(path.c_str());
  const auto out = pvg::testing::TestFolder("FilterErrorWriter") / "out.vtp";
  vtkNew<vtkPVGMeshWriter> writer;
  writer->SetInputConnection(reader->GetOutputPort());
  writer->SetFileName(out.string().c_str());
  pvg::FilterErrorObserver errors(reader);
  errors.Observe(writer);
  EXPECT_FALSE(writer->Write());
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_NE(std::string(writer->GetErrorMessage()).find("upstream failed"), std::string::npos)
    << writer->GetErrorMessage();
  EXPECT_EQ(errors.Message(), reader->GetErrorMessage()) << "the first error is the reader's";
}

TEST(FilterError, ObserversHearErrorsWithWarningDisplayOff)
{
  // pvg and pvg-studio turn VTK's display off; the error must still reach their observers.
  vtkObject::GlobalWarningDisplayOff();
  vtkNew<vtkPVGMeshReader> reader;
  const std::string path = MissingMesh();
  reader->SetFileName(path.c_str());
  vtkNew<CountingPolyData> downstream;
  downstream->SetInputConnection(reader->GetOutputPort());
  pvg::FilterErrorObserver errors(reader);
  downstream->Update();
  vtkObject::GlobalWarningDisplayOn();
  EXPECT_EQ(downstream->Calls, 0);
  ASSERT_TRUE(errors.HasError());
  EXPECT_EQ(errors.Message(), reader->GetErrorMessage());
  EXPECT_THROW(errors.ThrowIfError(), pvg::InputError);
}

TEST(FilterError, RunRequestPassesAndFails)
{
  vtkNew<vtkPVGMeshReader> filter;
  vtkNew<vtkInformationVector> outputs;
  vtkNew<vtkInformation> info;
  vtkNew<vtkPolyData> data;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(1, 2, 3);
  data->SetPoints(points);
  info->Set(vtkDataObject::DATA_OBJECT(), data);
  outputs->Append(info);
  std::string message = "stale";
  pvg::FilterErrorObserver errors(filter);
  EXPECT_EQ(pvg::RunRequest(filter, outputs, message, [] {}), 1);
  EXPECT_EQ(message, "");
  EXPECT_EQ(data->GetNumberOfPoints(), 1);
  EXPECT_FALSE(errors.HasError());
  EXPECT_EQ(pvg::RunRequest(filter, outputs, message, [] { throw pvg::InputError("bad\ninput"); }),
            0);
  EXPECT_EQ(message, "bad; input");
  EXPECT_EQ(errors.Message(), "bad; input");
  EXPECT_EQ(data->GetNumberOfPoints(), 0) << "a failed request empties its outputs";
  // Other exceptions are not PVG's one-line errors: they pass through.
  EXPECT_THROW(pvg::RunRequest(filter, outputs, message, [] { throw std::logic_error("bug"); }),
               std::logic_error);
}
