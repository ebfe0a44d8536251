// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGSketchNPRScene.h"

#include "pvgFeatureLines.h"
#include "vtkPVGSketchModel.h"

#include <vtkActor.h>
#include <vtkAlgorithmOutput.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkMath.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkShaderProperty.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>
#include <vtkWindowedSincPolyDataFilter.h>

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkPVGSketchNPRScene);

namespace
{
/// A surface made ready for drawing: smoothed, triangulated, with normals and its edges.
struct PreparedMesh
{
  vtkPolyData* Source = nullptr;
  vtkMTimeType SourceTime = 0;
  int Iterations = -1;
  double PassBand = -1.0;
  double FeatureAngle = -1.0;
  vtkSmartPointer<vtkPolyData> Mesh; ///< nullptr when the source is empty
  std::vector<pvg::Point3> Points;
  std::vector<pvg::MeshEdge> Edges;

  /// True when it was rebuilt.
  bool Prepare(vtkPolyData* source, int iterations, double passBand, double featureAngle,
               bool ownNormals)
  {
    const vtkMTimeType time = source ? source->GetMTime() : 0;
    if (source == this->Source && time == this->SourceTime && iterations == this->Iterations &&
        passBand == this->PassBand && featureAngle == this->FeatureAngle)
    {
      return false;
    }
    this->Source = source;
    this->SourceTime = time;
    this->Iterations = iterations;
    this->PassBand = passBand;
    this->FeatureAngle = featureAngle;
    this->Mesh = nullptr;
    this->Points.clear();
    this->Edges.clear();
    if (!source || source->GetNumberOfPoints() == 0 ||
        source->GetNumberOfPolys() + source->GetNumberOfStrips() == 0)
    {
      return true;
    }
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputData(source);
    triangles->PassLinesOff();
    triangles->PassVertsOff();
    vtkNew<vtkWindowedSincPolyDataFilter> smooth;
    smooth->SetInputConnection(triangles->GetOutputPort());
    smooth->SetNumberOfIterations(std::max(iterations, 1));
    smooth->SetPassBand(passBand);
    smooth->NormalizeCoordinatesOn();
    smooth->BoundarySmoothingOn();
    smooth->FeatureEdgeSmoothingOff();
    smooth->NonManifoldSmoothingOff();
    vtkAlgorithmOutput* shaped =
      iterations > 0 ? smooth->GetOutputPort() : triangles->GetOutputPort();
    if (ownNormals && source->GetPointData()->GetNormals())
    {
      // The sketch model's own normals (the gradient of its smoothed field, issue 15): the
      // triangle and smoothing filters pass point data through, and those normals are smoother
      // than any the smoothed triangles would give (no terraces).
      vtkAlgorithm* last = iterations > 0 ? static_cast<vtkAlgorithm*>(smooth.GetPointer())
                                          : static_cast<vtkAlgorithm*>(triangles.GetPointer());
      last->Update();
      this->Mesh = vtkPolyData::SafeDownCast(last->GetOutputDataObject(0));
    }
    else
    {
      vtkNew<vtkPolyDataNormals> normals;
      normals->SetInputConnection(shaped);
      normals->SplittingOff();
      normals->ConsistencyOff();
      normals->AutoOrientNormalsOff();
      normals->ComputeCellNormalsOff();
      normals->Update();
      this->Mesh = normals->GetOutput();
    }

    vtkPoints* points = this->Mesh->GetPoints();
    const vtkIdType n = points ? points->GetNumberOfPoints() : 0;
    this->Points.resize(std::size_t(n));
    for (vtkIdType i = 0; i < n; ++i)
    {
      points->GetPoint(i, this->Points[std::size_t(i)].data());
    }
    std::vector<std::array<std::int64_t, 3>> tris;
    tris.reserve(std::size_t(this->Mesh->GetNumberOfPolys()));
    auto it = vtk::TakeSmartPointer(this->Mesh->GetPolys()->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType count;
      const vtkIdType* ids;
      it->GetCurrentCell(count, ids);
      if (count == 3)
      {
        tris.push_back({ { ids[0], ids[1], ids[2] } });
      }
    }
    this->Edges = pvg::BuildMeshEdges(tris);
    return true;
  }
};

void AddPolyline(const std::vector<pvg::Point3>& line, vtkPoints* points, vtkCellArray* cells)
{
  if (line.size() < 2)
  {
    return;
  }
  cells->InsertNextCell(vtkIdType(line.size()));
  for (const auto& p : line)
  {
    cells->InsertCellPoint(points->InsertNextPoint(p.data()));
  }
}

void SetLines(vtkPolyData* output, vtkPoints* points, vtkCellArray* cells)
{
  output->Initialize();
  output->SetPoints(points);
  output->SetLines(cells);
}

void SetupLineActor(vtkActor* actor, vtkPolyData* lines)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(lines);
  mapper->ScalarVisibilityOff();
  actor->SetMapper(mapper);
  actor->GetProperty()->LightingOff();
  actor->PickableOff();
}
}

struct vtkPVGSketchNPRScene::Internals
{
  vtkSmartPointer<vtkPVGSketchModel> Model;
  vtkSmartPointer<vtkPolyData> Active;
  vtkSmartPointer<vtkPolyData> Deactivated;
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkSmartPointer<vtkRenderWindow> Window; ///< where the overlay was added
  vtkNew<vtkRenderer> Overlay;
  vtkNew<vtkCallbackCommand> Callback;
  unsigned long ObserverTag = 0;

  PreparedMesh ActiveMesh;
  PreparedMesh DeactivatedMesh;
  std::vector<double> ViewKey;

  vtkNew<vtkActor> SurfaceActor;
  vtkNew<vtkPolyDataMapper> SurfaceMapper;
  vtkNew<vtkActor> VisibleActor;
  vtkNew<vtkActor> HiddenActor;
  vtkNew<vtkActor> DeactivatedActor;
  vtkNew<vtkPolyData> VisibleLines;
  vtkNew<vtkPolyData> HiddenLines;
  vtkNew<vtkPolyData> DeactivatedLines;
};

vtkPVGSketchNPRScene::vtkPVGSketchNPRScene()
  : Impl(new Internals)
{
  Internals& d = *this->Impl;
  d.SurfaceMapper->ScalarVisibilityOff();
  d.SurfaceActor->SetMapper(d.SurfaceMapper);
  // Push the surface's depth back by its own slope (what glPolygonOffset's factor does), so
  // that lines on its silhouette and creases pass the depth test; local to this actor.
  d.SurfaceActor->GetShaderProperty()->AddFragmentShaderReplacement(
    "//VTK::Depth::Impl", true,
    "float pvgDepthSlope = length(vec2(dFdx(gl_FragCoord.z), dFdy(gl_FragCoord.z)));\n"
    "  gl_FragDepth = min(1.0, gl_FragCoord.z + 2.0 * pvgDepthSlope + 0.00002);\n",
    false);
  SetupLineActor(d.VisibleActor, d.VisibleLines);
  SetupLineActor(d.HiddenActor, d.HiddenLines);
  SetupLineActor(d.DeactivatedActor, d.DeactivatedLines);
  d.Overlay->SetLayer(1);
  d.Overlay->PreserveColorBufferOn();
  d.Overlay->PreserveDepthBufferOff();
  d.Overlay->InteractiveOff();
  d.Overlay->AddActor(d.HiddenActor);
  d.Overlay->AddActor(d.DeactivatedActor);
  d.Callback->SetClientData(this);
  d.Callback->SetCallback(&vtkPVGSketchNPRScene::OnStart);
}

vtkPVGSketchNPRScene::~vtkPVGSketchNPRScene()
{
  this->Detach();
  delete this->Impl;
}

void vtkPVGSketchNPRScene::SetModel(vtkPVGSketchModel* model)
{
  if (this->Impl->Model != model)
  {
    this->Impl->Model = model;
    this->Modified();
  }
}

vtkPVGSketchModel* vtkPVGSketchNPRScene::GetModel()
{
  return this->Impl->Model;
}

void vtkPVGSketchNPRScene::SetActiveSurface(vtkPolyData* surface)
{
  if (this->Impl->Active != surface)
  {
    this->Impl->Active = surface;
    this->Modified();
  }
}

vtkPolyData* vtkPVGSketchNPRScene::GetActiveSurface()
{
  return this->Impl->Active;
}

void vtkPVGSketchNPRScene::SetDeactivatedSurface(vtkPolyData* surface)
{
  if (this->Impl->Deactivated != surface)
  {
    this->Impl->Deactivated = surface;
    this->Modified();
  }
}

vtkPolyData* vtkPVGSketchNPRScene::GetDeactivatedSurface()
{
  return this->Impl->Deactivated;
}

vtkRenderer* vtkPVGSketchNPRScene::GetRenderer()
{
  return this->Impl->Renderer;
}

vtkRenderer* vtkPVGSketchNPRScene::GetOverlayRenderer()
{
  return this->Impl->Overlay;
}

vtkActor* vtkPVGSketchNPRScene::GetSurfaceActor()
{
  return this->Impl->SurfaceActor;
}

vtkActor* vtkPVGSketchNPRScene::GetVisibleLinesActor()
{
  return this->Impl->VisibleActor;
}

vtkActor* vtkPVGSketchNPRScene::GetHiddenLinesActor()
{
  return this->Impl->HiddenActor;
}

vtkActor* vtkPVGSketchNPRScene::GetDeactivatedLinesActor()
{
  return this->Impl->DeactivatedActor;
}

vtkPolyData* vtkPVGSketchNPRScene::GetVisibleLines()
{
  return this->Impl->VisibleLines;
}

vtkPolyData* vtkPVGSketchNPRScene::GetHiddenLines()
{
  return this->Impl->HiddenLines;
}

vtkPolyData* vtkPVGSketchNPRScene::GetDeactivatedLines()
{
  return this->Impl->DeactivatedLines;
}

void vtkPVGSketchNPRScene::SetRenderer(vtkRenderer* renderer)
{
  if (this->Impl->Renderer == renderer)
  {
    return;
  }
  this->Detach();
  this->Impl->Renderer = renderer;
  if (renderer)
  {
    renderer->AddActor(this->Impl->SurfaceActor);
    renderer->AddActor(this->Impl->VisibleActor);
    this->Impl->ObserverTag = renderer->AddObserver(vtkCommand::StartEvent, this->Impl->Callback);
    this->Attach();
  }
  this->Modified();
}

void vtkPVGSketchNPRScene::Attach()
{
  Internals& d = *this->Impl;
  vtkRenderWindow* window = d.Renderer ? d.Renderer->GetRenderWindow() : nullptr;
  if (!window || window == d.Window)
  {
    return;
  }
  if (d.Window)
  {
    d.Window->RemoveRenderer(d.Overlay);
  }
  d.Window = window;
  if (window->GetNumberOfLayers() < 2)
  {
    window->SetNumberOfLayers(2);
  }
  window->AddRenderer(d.Overlay);
}

void vtkPVGSketchNPRScene::Detach()
{
  Internals& d = *this->Impl;
  if (d.Renderer)
  {
    d.Renderer->RemoveObserver(d.ObserverTag);
    d.Renderer->RemoveActor(d.SurfaceActor);
    d.Renderer->RemoveActor(d.VisibleActor);
  }
  if (d.Window)
  {
    d.Window->RemoveRenderer(d.Overlay);
  }
  d.Window = nullptr;
  d.Renderer = nullptr;
  d.ObserverTag = 0;
}

void vtkPVGSketchNPRScene::OnStart(vtkObject*, unsigned long, void* self, void*)
{
  static_cast<vtkPVGSketchNPRScene*>(self)->Update();
}

void vtkPVGSketchNPRScene::Update()
{
  Internals& d = *this->Impl;
  this->Attach();

  // Appearance (cheap; set every time).
  vtkProperty* surface = d.SurfaceActor->GetProperty();
  surface->SetColor(this->SurfaceColor);
  surface->SetAmbient(0.55);
  surface->SetDiffuse(0.45);
  surface->SetSpecular(0.0);
  d.VisibleActor->GetProperty()->SetColor(this->LineColor);
  d.VisibleActor->GetProperty()->SetLineWidth(float(this->LineWidth));
  d.HiddenActor->GetProperty()->SetColor(this->LineColor);
  d.HiddenActor->GetProperty()->SetLineWidth(float(this->HiddenLineWidth));
  d.HiddenActor->SetVisibility(this->ShowHiddenLines);
  d.DeactivatedActor->GetProperty()->SetColor(this->DeactivatedColor);
  d.DeactivatedActor->GetProperty()->SetLineWidth(float(this->HiddenLineWidth));

  vtkPolyData* active = d.Model ? d.Model->GetSurface() : d.Active.GetPointer();
  vtkPolyData* deactivated =
    d.Model ? d.Model->GetDeactivatedSurface() : d.Deactivated.GetPointer();
  bool changed =
    d.ActiveMesh.Prepare(active, this->SmoothingIterations, this->PassBand, this->FeatureAngle,
                         d.Model != nullptr);
  changed |= d.DeactivatedMesh.Prepare(deactivated, this->SmoothingIterations, this->PassBand,
                                       this->FeatureAngle, d.Model != nullptr);
  if (changed)
  {
    if (d.ActiveMesh.Mesh)
    {
      d.SurfaceMapper->SetInputData(d.ActiveMesh.Mesh);
    }
    else
    {
      vtkNew<vtkPolyData> empty;
      d.SurfaceMapper->SetInputData(empty);
    }
  }
  d.SurfaceActor->SetVisibility(d.ActiveMesh.Mesh != nullptr);

  // The view: a camera (the renderer's, or a default one) and the viewport's size in pixels.
  vtkCamera* camera = d.Renderer ? d.Renderer->GetActiveCamera() : nullptr;
  vtkNew<vtkCamera> fallback;
  if (!camera)
  {
    camera = fallback;
  }
  int size[2] = { 300, 300 };
  double aspect = 1.0;
  if (d.Renderer && d.Renderer->GetRenderWindow())
  {
    const int* s = d.Renderer->GetSize();
    if (s[0] > 0 && s[1] > 0)
    {
      size[0] = s[0];
      size[1] = s[1];
    }
    aspect = double(size[0]) / size[1];
    // A copy, not the shared camera: vtkWindowToImageFilter swaps every renderer's camera
    // during a capture and restores them, which a shared one assigned here would break.
    d.Overlay->GetActiveCamera()->DeepCopy(camera);
    d.Overlay->SetViewport(d.Renderer->GetViewport());
  }
  vtkMatrix4x4* projection = camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1);

  std::vector<double> key;
  const double* position = camera->GetPosition();
  const double* focal = camera->GetFocalPoint();
  key.insert(key.end(), position, position + 3);
  key.insert(key.end(), focal, focal + 3);
  for (int i = 0; i < 16; ++i)
  {
    if (i / 4 != 2) // the depth row follows the clipping range, which dashes do not need
    {
      key.push_back(projection->GetElement(i / 4, i % 4));
    }
  }
  key.insert(key.end(),
             { double(size[0]), double(size[1]), this->DashLength, this->GapLength,
               double(this->ShowCreases) });
  if (changed || key != d.ViewKey)
  {
    d.ViewKey = key;
    pvg::FeatureView view;
    view.Eye = { { position[0], position[1], position[2] } };
    double direction[3] = { focal[0] - position[0], focal[1] - position[1],
                            focal[2] - position[2] };
    vtkMath::Normalize(direction);
    view.Direction = { { direction[0], direction[1], direction[2] } };
    view.Parallel = camera->GetParallelProjection() != 0;

    double m[16];
    vtkMatrix4x4::DeepCopy(m, projection);
    auto toDisplay = [&](const pvg::Point3& p) {
      const double x = m[0] * p[0] + m[1] * p[1] + m[2] * p[2] + m[3];
      const double y = m[4] * p[0] + m[5] * p[1] + m[6] * p[2] + m[7];
      double w = m[12] * p[0] + m[13] * p[1] + m[14] * p[2] + m[15];
      w = std::abs(w) < 1e-12 ? 1e-12 : w;
      return pvg::Point2{ { (x / w + 1.0) * 0.5 * size[0], (y / w + 1.0) * 0.5 * size[1] } };
    };

    auto lines = [&](const PreparedMesh& mesh, bool solid, vtkPolyData* solidOut,
                     vtkPolyData* dashedOut) {
      vtkNew<vtkPoints> solidPoints;
      vtkNew<vtkCellArray> solidCells;
      vtkNew<vtkPoints> dashPoints;
      vtkNew<vtkCellArray> dashCells;
      if (mesh.Mesh)
      {
        const std::vector<unsigned char> flags =
          pvg::ClassifyEdges(mesh.Points, mesh.Edges, view, this->FeatureAngle);
        std::vector<bool> selected(flags.size());
        const unsigned char wanted = pvg::FeatureSilhouette | pvg::FeatureBoundary |
          (this->ShowCreases ? pvg::FeatureCrease : 0);
        for (std::size_t i = 0; i < flags.size(); ++i)
        {
          selected[i] = (flags[i] & wanted) != 0;
        }
        for (const auto& chain : pvg::ChainEdges(mesh.Edges, selected))
        {
          std::vector<pvg::Point3> world(chain.size());
          std::vector<pvg::Point2> display(chain.size());
          for (std::size_t i = 0; i < chain.size(); ++i)
          {
            world[i] = mesh.Points[std::size_t(chain[i])];
            display[i] = toDisplay(world[i]);
          }
          if (solid)
          {
            AddPolyline(world, solidPoints, solidCells);
          }
          for (const auto& dash :
               pvg::SplitIntoDashes(world, display, this->DashLength, this->GapLength))
          {
            AddPolyline(dash, dashPoints, dashCells);
          }
        }
      }
      if (solidOut)
      {
        SetLines(solidOut, solidPoints, solidCells);
      }
      SetLines(dashedOut, dashPoints, dashCells);
    };
    lines(d.ActiveMesh, true, d.VisibleLines, d.HiddenLines);
    lines(d.DeactivatedMesh, false, nullptr, d.DeactivatedLines);
  }

  // The renderer resets the clipping range to what it holds; the deactivated lines are drawn
  // by the overlay, so widen the range to keep them.
  if (d.Renderer && d.DeactivatedMesh.Mesh)
  {
    double bounds[6];
    d.DeactivatedMesh.Mesh->GetBounds(bounds);
    double direction[3];
    camera->GetDirectionOfProjection(direction);
    double nearest = VTK_DOUBLE_MAX, farthest = -VTK_DOUBLE_MAX;
    for (int c = 0; c < 8; ++c)
    {
      const double p[3] = { bounds[c & 1], bounds[2 + ((c >> 1) & 1)], bounds[4 + ((c >> 2) & 1)] };
      const double depth = (p[0] - position[0]) * direction[0] +
        (p[1] - position[1]) * direction[1] + (p[2] - position[2]) * direction[2];
      nearest = std::min(nearest, depth);
      farthest = std::max(farthest, depth);
    }
    const double* range = camera->GetClippingRange();
    double wanted[2] = { range[0], std::max(range[1], farthest * 1.01) };
    if (nearest * 0.99 > 0.0 && nearest * 0.99 < range[0])
    {
      wanted[0] = nearest * 0.99;
    }
    if (wanted[0] != range[0] || wanted[1] != range[1])
    {
      camera->SetClippingRange(wanted);
    }
  }
}

void vtkPVGSketchNPRScene::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Model: " << this->Impl->Model.GetPointer() << "\n";
  os << indent << "ActiveSurface: " << this->Impl->Active.GetPointer() << "\n";
  os << indent << "DeactivatedSurface: " << this->Impl->Deactivated.GetPointer() << "\n";
  os << indent << "Renderer: " << this->Impl->Renderer.GetPointer() << "\n";
  os << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
  os << indent << "PassBand: " << this->PassBand << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "ShowCreases: " << this->ShowCreases << "\n";
  os << indent << "ShowHiddenLines: " << this->ShowHiddenLines << "\n";
  os << indent << "DashLength: " << this->DashLength << "\n";
  os << indent << "GapLength: " << this->GapLength << "\n";
  os << indent << "LineWidth: " << this->LineWidth << "\n";
  os << indent << "HiddenLineWidth: " << this->HiddenLineWidth << "\n";
  os << indent << "SurfaceColor: " << this->SurfaceColor[0] << " " << this->SurfaceColor[1] << " "
     << this->SurfaceColor[2] << "\n";
  os << indent << "LineColor: " << this->LineColor[0] << " " << this->LineColor[1] << " "
     << this->LineColor[2] << "\n";
  os << indent << "DeactivatedColor: " << this->DeactivatedColor[0] << " "
     << this->DeactivatedColor[1] << " " << this->DeactivatedColor[2] << "\n";
}
