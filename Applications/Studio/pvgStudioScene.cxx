// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgStudioScene.h"

#include "pvgAnatomicalView.h"
#include "pvgCamera.h"
#include "pvgError.h"
#include "pvgMeshIO.h"
#include "pvgPatientSpace.h"
#include "pvgVolumeIO.h"
#include "vtkPVGTransferFunctionPreset.h"
#include "vtkPVGVolumeScene.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>

#include <chrono>
#include <sstream>

namespace pvg
{
StudioScene::StudioScene()
  : Renderer(vtkSmartPointer<vtkRenderer>::New())
  , VolumeScene(vtkSmartPointer<vtkPVGVolumeScene>::New())
  , MeshActor(vtkSmartPointer<vtkActor>::New())
{
  this->Renderer->SetBackground(0.11, 0.12, 0.15);
  vtkNew<vtkPolyDataMapper> mapper;
  this->MeshActor->SetMapper(mapper);
  // A bone-like colour that reads well on the dark background.
  this->MeshActor->GetProperty()->SetColor(0.82, 0.78, 0.70);
  this->MeshActor->GetProperty()->SetSpecular(0.1);
  this->MeshActor->GetProperty()->SetSpecularPower(20.0);
}

StudioScene::~StudioScene() = default;

vtkRenderer* StudioScene::renderer() const
{
  return this->Renderer;
}

vtkImageData* StudioScene::volume() const
{
  return this->Volume;
}

void StudioScene::setInteractive(bool interactive)
{
  this->VolumeScene->SetInteractive(interactive);
}

vtkVolume* StudioScene::volumeProp() const
{
  return this->Volume ? this->VolumeScene->GetVolume() : nullptr;
}

vtkPolyData* StudioScene::mesh() const
{
  return this->Mesh;
}

void StudioScene::open(const std::string& path)
{
  const auto started = std::chrono::steady_clock::now();
  auto since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
  };
  if (IsMeshPath(path))
  {
    // A mesh written for the volume shown (in its patient frame) is drawn in its data frame.
    vtkSmartPointer<vtkPolyData> mesh =
      this->Volume ? ReadMeshForVolume(path, this->Volume) : ReadMesh(path);
    if (!mesh || mesh->GetNumberOfPoints() == 0)
    {
      throw InputError(path + ": the mesh has no points");
    }
    this->ReadMs = since(started);
    const auto shown = std::chrono::steady_clock::now();
    this->showMesh(mesh);
    this->SetupMs = since(shown);
  }
  else
  {
    vtkSmartPointer<vtkImageData> image = ReadVolume(path);
    if (!image || !image->GetPointData()->GetScalars())
    {
      throw InputError(path + ": the volume has no scalars");
    }
    this->ReadMs = since(started);
    const auto shown = std::chrono::steady_clock::now();
    this->showVolume(image);
    this->SetupMs = since(shown);
  }
  this->Current.Path = path;
}

void StudioScene::showVolume(vtkImageData* image)
{
  this->Renderer->RemoveAllViewProps();
  this->Mesh = nullptr;
  this->Volume = image;
  this->VolumeScene->SetInputData(image);
  this->VolumeScene->Update();
  this->Renderer->AddVolume(this->VolumeScene->GetVolume());

  Info info;
  info.What = Kind::Volume;
  image->GetDimensions(info.Dimensions.data());
  image->GetSpacing(info.Spacing.data());
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  info.Components = scalars->GetNumberOfComponents();
  scalars->GetRange(info.ScalarRange.data(), 0);
  this->Current = info;
}

void StudioScene::showMesh(vtkPolyData* mesh)
{
  this->Renderer->RemoveAllViewProps();
  this->Volume = nullptr;
  this->Mesh = mesh;
  auto* mapper = vtkPolyDataMapper::SafeDownCast(this->MeshActor->GetMapper());
  mapper->SetInputData(mesh);
  // Colour by the mesh's own scalars when it has them (labels, curvature), else one colour.
  mapper->SetScalarVisibility(mesh->GetPointData()->GetScalars() != nullptr);
  this->Renderer->AddActor(this->MeshActor);

  Info info;
  info.What = Kind::Mesh;
  info.Points = mesh->GetNumberOfPoints();
  info.Cells = mesh->GetNumberOfCells();
  this->Current = info;
}

void StudioScene::setPreset(const std::string& nameOrPath)
{
  vtkNew<vtkPVGTransferFunctionPreset> preset;
  if (!preset->Load(nameOrPath.c_str()))
  {
    throw InputError(OneLine(preset->GetErrorMessage()));
  }
  this->VolumeScene->SetPreset(preset);
  if (this->Volume)
  {
    this->VolumeScene->Update();
  }
}

std::string StudioScene::presetName() const
{
  if (!this->Volume)
  {
    return "";
  }
  vtkPVGTransferFunctionPreset* preset = this->VolumeScene->GetPreset();
  return preset ? preset->GetName() : "";
}

vtkPVGTransferFunctionPreset* StudioScene::preset() const
{
  return this->Volume ? this->VolumeScene->GetPreset() : nullptr;
}

void StudioScene::setView(const std::string& view, int width, int height)
{
  const AnatomicalView which = ParseAnatomicalView(view); // throws for unknown names
  this->View = AnatomicalViewName(which);
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  if (this->Volume)
  {
    this->VolumeScene->SetAnatomicalView(camera, this->View.c_str(), width, height);
  }
  else if (this->Mesh)
  {
    // Meshes carry no patient orientation: their axes are taken as LPS.
    double bounds[6];
    this->Mesh->GetBounds(bounds);
    const Direction3 identity{ 1, 0, 0, 0, 1, 0, 0, 0, 1 };
    ApplyCamera(AnatomicalCamera(which, bounds, identity, width, height), camera);
    this->Renderer->ResetCameraClippingRange();
  }
}

void StudioScene::resetView(int width, int height)
{
  this->setView(this->View, width, height);
}

std::string DescribeDimensions(const StudioScene::Info& info)
{
  std::ostringstream text;
  if (info.What == StudioScene::Kind::Volume)
  {
    text << info.Dimensions[0] << " x " << info.Dimensions[1] << " x " << info.Dimensions[2];
    if (info.Components > 1)
    {
      text << " x " << info.Components;
    }
  }
  else if (info.What == StudioScene::Kind::Mesh)
  {
    text << info.Points << " points, " << info.Cells << " cells";
  }
  return text.str();
}
}
