// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGVolumeCatcher.h"

#include "pvgCatcherImages.h"
#include "pvgError.h"
#include "pvgFilterError.h"
#include "pvgLabelSurface.h"
#include "pvgVolumeCatcher.h"
#include "pvgVolumeIO.h"
#include "vtkPVGStroke.h"
#include "vtkPVGTransferFunctionPreset.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkUnsignedCharArray.h>

#include <chrono>
#include <sstream>

vtkStandardNewMacro(vtkPVGVolumeCatcher);
vtkCxxSetObjectMacro(vtkPVGVolumeCatcher, Stroke, vtkPVGStroke);
vtkCxxSetObjectMacro(vtkPVGVolumeCatcher, Preset, vtkPVGTransferFunctionPreset);
vtkCxxSetObjectMacro(vtkPVGVolumeCatcher, CurrentMask, vtkImageData);

vtkPVGVolumeCatcher::vtkPVGVolumeCatcher()
{
  const pvg::CatcherOptions defaults; // each default is written once, there
  this->Q = defaults.Q;
  this->ErrorMargin = defaults.ErrorMarginPixels;
  this->Continuity = defaults.Continuity;
  this->GradientWeighting = defaults.GradientWeighting;
  this->SeedOutsideStroke = defaults.SeedOutsideStroke;
  this->AssignUnseededRegions = defaults.AssignUnseeded;
  this->DropInvisibleSeeds = defaults.DropInvisibleSeeds;
  this->KeepHoles = defaults.KeepHoles;
  this->PeelBoundary = defaults.PeelBoundary;
  this->DepthBound = defaults.DepthBound;
  this->SetNumberOfOutputPorts(3);
}

vtkPVGVolumeCatcher::~vtkPVGVolumeCatcher()
{
  this->SetStroke(nullptr);
  this->SetPreset(nullptr);
  this->SetCurrentMask(nullptr);
}

vtkPolyData* vtkPVGVolumeCatcher::GetSurface()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(1));
}

vtkPolyData* vtkPVGVolumeCatcher::GetPathAndConstraints()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(2));
}

vtkMTimeType vtkPVGVolumeCatcher::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  for (vtkObject* o :
       { static_cast<vtkObject*>(this->Stroke), static_cast<vtkObject*>(this->Preset),
         static_cast<vtkObject*>(this->CurrentMask) })
  {
    if (o)
    {
      t = std::max(t, o->GetMTime());
    }
  }
  return t;
}

int vtkPVGVolumeCatcher::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkImageData" : "vtkPolyData");
  return 1;
}

int vtkPVGVolumeCatcher::RequestInformation(vtkInformation* request,
                                            vtkInformationVector** inputVector,
                                            vtkInformationVector* outputVector)
{
  this->Superclass::RequestInformation(request, inputVector, outputVector);
  vtkDataObject::SetPointDataActiveScalarInfo(outputVector->GetInformationObject(0),
                                              VTK_UNSIGNED_CHAR, 1);
  return 1;
}

namespace
{
vtkSmartPointer<vtkPolyData> PathAndConstraints(const pvg::CatcherResult& result)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines, verts;
  vtkNew<vtkUnsignedCharArray> kind;
  kind->SetName("Constraint"); // 0 path, 1 foreground, 2 background
  std::vector<vtkIdType> path;
  for (const pvg::Vec3& p : result.Constraints.Path)
  {
    path.push_back(points->InsertNextPoint(p.data()));
    kind->InsertNextValue(0);
  }
  if (!path.empty())
  {
    if (result.Lattice.Closed)
    {
      path.push_back(path.front());
    }
    lines->InsertNextCell(static_cast<vtkIdType>(path.size()), path.data());
  }
  auto addVerts = [&](const std::vector<pvg::Vec3>& list, unsigned char label) {
    for (const pvg::Vec3& p : list)
    {
      const vtkIdType id = points->InsertNextPoint(p.data());
      verts->InsertNextCell(1, &id);
      kind->InsertNextValue(label);
    }
  };
  addVerts(result.Constraints.Foreground, 1);
  addVerts(result.Constraints.Background, 2);
  out->SetPoints(points);
  out->SetLines(lines);
  out->SetVerts(verts);
  out->GetPointData()->AddArray(kind);
  return out;
}
}

int vtkPVGVolumeCatcher::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                     vtkInformationVector* outputVector)
{
  const auto start = std::chrono::steady_clock::now();
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  vtkImageData* mask = vtkImageData::GetData(outputVector, 0);
  vtkPolyData* surface = vtkPolyData::GetData(outputVector, 1);
  vtkPolyData* path = vtkPolyData::GetData(outputVector, 2);
  mask->Initialize();
  surface->Initialize();
  path->Initialize();
  this->ErrorMessage.clear();
  this->VoxelCount = 0;
  this->VolumeMM3 = 0.0;
  this->QUsed = 0.0;
  this->PathPoints = 0;
  this->TimingsJSON = "{}";

  try
  {
    if (!this->Stroke)
    {
      throw pvg::InputError("no stroke is set");
    }
    if (!input || input->GetNumberOfPoints() == 0)
    {
      throw pvg::InputError("the volume is empty");
    }
    pvg::CatcherInput in;
    const pvg::ScalarGrid geometry = pvg::GeometryOf(input);
    in.Dims = geometry.Dims;
    in.Spacing = geometry.Spacing;
    in.Origin = geometry.Origin;
    in.Grey = pvg::GreyValues(input);
    if (this->Preset)
    {
      in.Perceived = pvg::PerceivedValues(in.Grey, input, &this->Preset->GetPreset());
    }
    in.TheStroke = this->Stroke->GetStroke();
    in.Mode = static_cast<pvg::CatchMode>(this->Mode);
    std::vector<std::uint8_t> current;
    if (this->Mode != REPLACE)
    {
      if (!this->CurrentMask ||
          this->CurrentMask->GetNumberOfPoints() != input->GetNumberOfPoints())
      {
        throw pvg::InputError("a correction stroke needs the current mask, of the volume's size");
      }
      vtkDataArray* values = this->CurrentMask->GetPointData()->GetScalars();
      current.resize(static_cast<std::size_t>(input->GetNumberOfPoints()));
      for (vtkIdType i = 0; values && i < values->GetNumberOfTuples(); ++i)
      {
        current[i] = values->GetComponent(i, 0) != 0.0;
      }
      in.CurrentMask = &current;
    }
    pvg::CatcherOptions options;
    options.Q = this->Q;
    options.ErrorMarginPixels = this->ErrorMargin;
    options.Continuity = this->Continuity;
    options.GradientWeighting = this->GradientWeighting;
    options.SeedOutsideStroke = this->SeedOutsideStroke;
    options.AssignUnseeded = this->AssignUnseededRegions;
    options.KeepHoles = this->KeepHoles;
    options.PeelBoundary = this->PeelBoundary;
    options.DepthBound = this->DepthBound;
    options.DropInvisibleSeeds = this->DropInvisibleSeeds;
    const pvg::CatcherResult result =
      pvg::CatchVolume(std::move(in), options, [this](double f, const char* stage) {
        this->SetProgressText(stage);
        this->UpdateProgress(0.9 * f);
      });

    mask->CopyStructure(input);
    vtkNew<vtkUnsignedCharArray> labels;
    labels->SetName("Mask");
    labels->SetNumberOfValues(static_cast<vtkIdType>(result.Mask.size()));
    unsigned char* out = labels->GetPointer(0);
    vtkSMPTools::For(
      0, static_cast<vtkIdType>(result.Mask.size()), [&](vtkIdType begin, vtkIdType end) {
        std::copy(result.Mask.begin() + begin, result.Mask.begin() + end, out + begin);
      });
    mask->GetPointData()->SetScalars(labels);
    pvg::CopyVolumeHeader(input, mask);
    path->ShallowCopy(PathAndConstraints(result));

    std::ostringstream timings;
    timings << "{";
    for (const auto& t : result.Timings)
    {
      timings << "\"" << t.Stage << "\": " << t.Milliseconds << ", ";
    }
    double surfaceMs = 0.0;
    if (this->GenerateSurface)
    {
      const auto s0 = std::chrono::steady_clock::now();
      this->SetProgressText("surface");
      this->UpdateProgress(0.9);
      surface->ShallowCopy(pvg::LabelSurface(mask));
      surfaceMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - s0).count();
    }
    const double total =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    timings << "\"surface\": " << surfaceMs << ", \"total\": " << total << "}";
    this->TimingsJSON = timings.str();

    double spacing[3];
    input->GetSpacing(spacing);
    this->VoxelCount = static_cast<vtkIdType>(result.Voxels);
    this->VolumeMM3 = double(result.Voxels) * spacing[0] * spacing[1] * spacing[2];
    this->QUsed = result.QUsed;
    this->PathPoints = static_cast<int>(result.Constraints.Path.size());
  }
  catch (const pvg::Error& e)
  {
    return pvg::FailRequest(this, outputVector, this->ErrorMessage, e.what());
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPVGVolumeCatcher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Stroke: " << this->Stroke << "\n";
  os << indent << "Preset: " << this->Preset << "\n";
  os << indent << "Q: " << this->Q << (this->Q == 0.0 ? " (chosen per stroke)" : "") << "\n";
  os << indent << "ErrorMargin: " << this->ErrorMargin << "\n";
  os << indent << "Continuity: " << this->Continuity << "\n";
  os << indent << "SeedOutsideStroke: " << this->SeedOutsideStroke << "\n";
  os << indent << "AssignUnseededRegions: " << this->AssignUnseededRegions << "\n";
  os << indent << "DropInvisibleSeeds: " << this->DropInvisibleSeeds << "\n";
  os << indent << "KeepHoles: " << this->KeepHoles << "\n";
  os << indent << "PeelBoundary: " << this->PeelBoundary << "\n";
  os << indent << "DepthBound: " << this->DepthBound << "\n";
  os << indent << "Mode: " << this->Mode << "\n";
  os << indent << "GenerateSurface: " << this->GenerateSurface << "\n";
}
