// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgTopologyView.h"

#include "pvgContourGeometry.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkImageActor.h>
#include <vtkImageData.h>
#include <vtkImageProperty.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>

namespace pvg
{
namespace
{
/// Height of the thumbnail strip, a fraction of the view.
constexpr double StripFraction = 0.22;
/// At least this many thumbnail slots, so one candidate does not fill the strip.
constexpr int MinimumSlots = 4;

const double Background[3] = { 0.11, 0.12, 0.15 }; // the studio's (pvgStudioScene.cxx)
const double ThumbBackground[3] = { 0.16, 0.17, 0.21 };
const double PickedBackground[3] = { 0.24, 0.31, 0.45 };

/// Looks at bounds from the front, a little from the right and above, z up.
void PlaceMeshCamera(vtkRenderer* renderer, const double bounds[6], double zoom)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  const double c[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
                        0.5 * (bounds[4] + bounds[5]) };
  camera->ParallelProjectionOff();
  camera->SetFocalPoint(c);
  camera->SetPosition(c[0] + 0.55, c[1] - 1.5, c[2] + 0.75);
  camera->SetViewUp(0.0, 0.0, 1.0);
  renderer->ResetCamera(bounds);
  camera->Dolly(zoom);
  renderer->ResetCameraClippingRange(bounds);
}

vtkSmartPointer<vtkActor> LineActor(double r, double g, double b, double width)
{
  auto actor = vtkSmartPointer<vtkActor>::New();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->ScalarVisibilityOff();
  mapper->SetInputData(vtkNew<vtkPolyData>());
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  actor->GetProperty()->SetLineWidth(width);
  actor->GetProperty()->LightingOff();
  return actor;
}

void SetInput(vtkActor* actor, vtkPolyData* data)
{
  vtkPolyDataMapper::SafeDownCast(actor->GetMapper())->SetInputData(data);
}
}

TopologyView::TopologyView()
  : SliceContours(LineActor(1.0, 0.86, 0.1, 2.5))
  , OtherContours(LineActor(0.35, 0.7, 0.95, 1.0))
  , MeshContours(LineActor(1.0, 0.55, 0.1, 2.0))
{
  this->Main->SetBackground(Background);
  this->Main->SetActiveCamera(this->SliceCamera);
  this->Main->AddViewProp(this->SliceImage);
  this->Main->AddActor(this->OtherContours);
  this->Main->AddActor(this->SliceContours);
  vtkNew<vtkPolyDataMapper> meshMapper;
  meshMapper->ScalarVisibilityOff();
  meshMapper->SetInputData(vtkNew<vtkPolyData>());
  this->MeshActor->SetMapper(meshMapper);
  this->MeshActor->GetProperty()->SetColor(0.82, 0.78, 0.70);
  this->MeshActor->GetProperty()->SetSpecular(0.15);
  this->MeshActor->GetProperty()->SetSpecularPower(20.0);
  this->Main->AddActor(this->MeshActor);
  this->Main->AddActor(this->MeshContours);
  this->Caption->GetTextProperty()->SetFontSize(15);
  this->Caption->GetTextProperty()->SetColor(0.92, 0.92, 0.92);
  this->Caption->SetPosition(10, 10);
  this->Main->AddViewProp(this->Caption);
  this->Main->ResetCamera(-10, 10, -10, 10, -10, 10);
  this->MeshActor->VisibilityOff();
  this->MeshContours->VisibilityOff();
  this->Strip->SetViewport(0.0, 0.0, 1.0, StripFraction);
  this->Strip->SetBackground(ThumbBackground);
  this->Strip->InteractiveOff();
}

TopologyView::~TopologyView() = default;

void TopologyView::attach(vtkRenderWindow* window)
{
  window->AddRenderer(this->Main);
  if (!this->Thumbs.empty())
  {
    window->AddRenderer(this->Strip);
  }
  for (vtkRenderer* thumb : this->Thumbs)
  {
    window->AddRenderer(thumb);
  }
}

void TopologyView::detach(vtkRenderWindow* window)
{
  window->RemoveRenderer(this->Main);
  window->RemoveRenderer(this->Strip);
  for (vtkRenderer* thumb : this->Thumbs)
  {
    window->RemoveRenderer(thumb);
  }
}

void TopologyView::setCandidates(const std::vector<ListedCandidate>& candidates,
                                 vtkRenderWindow* window)
{
  if (window)
  {
    for (vtkRenderer* thumb : this->Thumbs)
    {
      window->RemoveRenderer(thumb);
    }
    // Slots without a candidate would show the window's uncleared pixels: cover the strip.
    window->RemoveRenderer(this->Strip);
    if (!candidates.empty())
    {
      window->AddRenderer(this->Strip);
    }
  }
  this->Thumbs.clear();
  const int n = int(candidates.size());
  const int places = std::max(n, MinimumSlots);
  for (int i = 0; i < n; ++i)
  {
    auto thumb = vtkSmartPointer<vtkRenderer>::New();
    thumb->SetViewport(double(i) / places, 0.0, double(i + 1) / places, StripFraction);
    thumb->SetBackground(ThumbBackground);
    thumb->InteractiveOff(); // clicks pick (thumbnailAt), they do not move its camera
    const ListedCandidate& c = candidates[i];
    if (c.Preview && c.Preview->GetNumberOfPoints() > 0)
    {
      vtkNew<vtkActor> actor;
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputData(c.Preview);
      mapper->ScalarVisibilityOff();
      actor->SetMapper(mapper);
      actor->GetProperty()->SetColor(0.82, 0.78, 0.70);
      thumb->AddActor(actor);
      PlaceMeshCamera(thumb, c.Preview->GetBounds(), 1.3);
    }
    vtkNew<vtkTextActor> label;
    label->SetInput(
      (c.Preview ? QStringLiteral("#%1  %2 sp  %3") : QStringLiteral("#%1  %2 sp  %3  (no mesh)"))
        .arg(i)
        .arg(c.SingularPoints)
        .arg(c.Objective, 0, 'f', 1)
        .toUtf8()
        .constData());
    label->GetTextProperty()->SetFontSize(13);
    label->GetTextProperty()->SetColor(0.9, 0.9, 0.9);
    label->SetPosition(6, 6);
    thumb->AddViewProp(label);
    this->Thumbs.push_back(thumb);
    if (window)
    {
      window->AddRenderer(thumb);
    }
  }
  this->Main->SetViewport(0.0, n > 0 ? StripFraction : 0.0, 1.0, 1.0);
  if (candidates.empty())
  {
    this->HasMesh = false;
  }
}

void TopologyView::markPicked(int index)
{
  for (std::size_t i = 0; i < this->Thumbs.size(); ++i)
  {
    this->Thumbs[i]->SetBackground(int(i) == index ? PickedBackground : ThumbBackground);
  }
}

int TopologyView::thumbnailAt(int x, int y) const
{
  for (std::size_t i = 0; i < this->Thumbs.size(); ++i)
  {
    if (this->Thumbs[i]->IsInViewport(x, y))
    {
      return int(i);
    }
  }
  return -1;
}

void TopologyView::setMode(Mode mode, bool volume)
{
  this->Shown = mode == Mode::Mesh && this->HasMesh ? Mode::Mesh : Mode::Slice;
  const bool slice = this->Shown == Mode::Slice;
  this->Main->SetActiveCamera(slice ? this->SliceCamera.Get() : this->MeshCamera.Get());
  this->SliceImage->SetVisibility(slice && volume);
  this->SliceContours->SetVisibility(slice);
  this->OtherContours->SetVisibility(slice);
  this->MeshActor->SetVisibility(!slice);
  this->MeshContours->SetVisibility(!slice);
}

void TopologyView::setMesh(vtkPolyData* mesh, const ContourStack& stack, const QString& caption,
                           bool resetCamera)
{
  this->HasMesh = mesh != nullptr;
  SetInput(this->MeshActor, mesh ? mesh : vtkNew<vtkPolyData>().GetPointer());
  vtkNew<vtkPolyData> lines;
  ContourStackToPolyData(stack, lines);
  SetInput(this->MeshContours, lines);
  this->Caption->SetInput(caption.toUtf8().constData());
  if (mesh && resetCamera)
  {
    this->Main->SetActiveCamera(this->MeshCamera);
    PlaceMeshCamera(this->Main, mesh->GetBounds(), 1.2);
    this->Main->SetActiveCamera(this->Shown == Mode::Slice ? this->SliceCamera.Get()
                                                           : this->MeshCamera.Get());
  }
}

void TopologyView::resetSliceCamera(vtkImageData* v, double z)
{
  double b[6];
  v->GetBounds(b);
  const double cx = 0.5 * (b[0] + b[1]);
  const double cy = 0.5 * (b[2] + b[3]);
  const double radius = 0.5 * std::hypot(b[1] - b[0], b[3] - b[2]);
  vtkCamera* camera = this->SliceCamera;
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(cx, cy, z);
  camera->SetPosition(cx, cy, z + 4.0 * radius + 1.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetParallelScale(0.8 * radius);
  this->SliceCameraSet = true;
}

void TopologyView::showSlice(vtkImageData* v, int k, double z, const ContourStack& stack, int at,
                             const QString& caption)
{
  ContourStack current;
  ContourStack rest;
  for (int i = 0; i < int(stack.Slices.size()); ++i)
  {
    ContourSlice s = stack.Slices[i];
    // Lifted a little towards the camera, so the image plane does not hide them.
    const double lift = v ? 0.05 * std::abs(v->GetSpacing()[2]) : 0.0;
    s.Z = z + lift;
    (i == at ? current : rest).Slices.push_back(std::move(s));
  }
  vtkNew<vtkPolyData> here;
  vtkNew<vtkPolyData> others;
  ContourStackToPolyData(current, here);
  ContourStackToPolyData(rest, others);
  SetInput(this->SliceContours, here);
  SetInput(this->OtherContours, others);
  if (v)
  {
    const int* e = v->GetExtent();
    const int slice = std::clamp(e[4] + k, e[4], e[5]);
    this->SliceImage->SetInputData(v);
    this->SliceImage->SetDisplayExtent(e[0], e[1], e[2], e[3], slice, slice);
    double range[2] = { 0.0, 1.0 };
    if (vtkDataArray* scalars = v->GetPointData()->GetScalars())
    {
      scalars->GetRange(range, 0);
    }
    this->SliceImage->GetProperty()->SetColorWindow(std::max(range[1] - range[0], 1e-6));
    this->SliceImage->GetProperty()->SetColorLevel(0.5 * (range[0] + range[1]));
    this->SliceImage->GetProperty()->SetInterpolationTypeToLinear();
    if (!this->SliceCameraSet)
    {
      this->resetSliceCamera(v, z);
    }
    // Follow the slice with the camera, keeping its zoom and pan.
    vtkCamera* camera = this->SliceCamera;
    double f[3], p[3];
    camera->GetFocalPoint(f);
    camera->GetPosition(p);
    const double dz = z - f[2];
    camera->SetFocalPoint(f[0], f[1], f[2] + dz);
    camera->SetPosition(p[0], p[1], p[2] + dz);
  }
  this->SliceImage->SetVisibility(this->Shown == Mode::Slice && v != nullptr);
  if (this->Shown == Mode::Slice)
  {
    this->Caption->SetInput(caption.toUtf8().constData());
    this->Main->ResetCameraClippingRange();
  }
}
}
