// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Not a test: renders the pictures of Documentation/cutting.md with the program itself.
//   pvg-cutting-pictures OUT.png
// Three views side by side: the shared bunny (holes closed) cut by a wavy stroke, a torus cut
// through its hole, and a nested "egg" (a yolk inside its white) cut by one stroke. The part on
// the left of each stroke is moved away from the cut; caps are orange, the yolk's caps yellow.
#include "pvgCuttingTestMeshes.h"
#include "pvgDataLocator.h"
#include "pvgMeshCut.h"
#include "pvgPolyDataMesh.h"
#include "pvgSolidMesh.h"
#include "pvgStrokeCutSurface.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <cmath>
#include <iostream>

namespace
{
using namespace pvg;

/// Adds every piece to the renderer: left pieces moved by `offset`, caps coloured.
void AddPieces(vtkRenderer* renderer, const CutResult& cut, const Vec3& offset)
{
  const unsigned char surface[3][3] = { { 200, 200, 190 }, { 150, 190, 230 }, { 200, 200, 190 } };
  const unsigned char caps[3][3] = { { 235, 130, 40 }, { 250, 215, 60 }, { 235, 130, 40 } };
  for (const CutPiece& piece : cut.Pieces)
  {
    IndexedMesh mesh = piece.Solid.ToIndexedMesh();
    if (piece.Side == NegativeSide)
    {
      for (Vec3& p : mesh.Points)
      {
        p = Add(p, offset);
      }
    }
    vtkNew<vtkPolyData> data;
    IndexedMeshToPolyData(mesh, data);
    vtkNew<vtkUnsignedCharArray> colours;
    colours->SetName("Colours");
    colours->SetNumberOfComponents(3);
    const std::size_t source = std::min<std::size_t>(piece.Source, 2);
    for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
    {
      const unsigned char* c = mesh.Patches[t] == CapPatch ? caps[source] : surface[source];
      colours->InsertNextTypedTuple(c);
    }
    data->GetCellData()->SetScalars(colours);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(data);
    mapper->SetColorModeToDirectScalars();
    mapper->SetScalarModeToUseCellData();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    if (piece.Source == 0 && cut.SourceVolumes.size() > 1)
    {
      actor->GetProperty()->SetOpacity(0.45); // the white of the egg, to show the yolk
    }
    renderer->AddActor(actor);
  }
}

vtkSmartPointer<vtkRenderer> View(double x0, double x1)
{
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetViewport(x0, 0, x1, 1);
  renderer->SetBackground(1, 1, 1);
  return renderer;
}

Stroke Wavy(const Camera& camera, const std::array<double, 6>& b, double amplitude, double shift)
{
  const CameraFrame frame(camera);
  Stroke stroke;
  stroke.Camera = camera;
  const double cy = (b[2] + b[3]) / 2, h = b[3] - b[2];
  for (int k = 0; k <= 40; ++k)
  {
    const double t = k / 40.0;
    const auto d =
      frame.Project({ b[0] + t * (b[1] - b[0]), cy + shift * h + amplitude * h * std::sin(6 * t),
                      (b[4] + b[5]) / 2 });
    stroke.Points.push_back({ d[0], d[1] });
  }
  return stroke;
}
}

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::cerr << "usage: pvg-cutting-pictures OUT.png\n";
    return 2;
  }
  vtkNew<vtkRenderWindow> window;
  window->SetSize(1500, 500);
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(8);

  // The bunny: holes closed, then a wavy stroke on a front view (the bunny's y is up).
  const std::string bunnyPath = FindDataFile("bunny.ply");
  auto bunnyView = View(0, 1.0 / 3);
  if (!bunnyPath.empty())
  {
    const SolidMesh bunny =
      SolidMesh::FromIndexedMesh(CloseHoles(test::ReadPLY(bunnyPath), "bunny.ply"), "bunny.ply");
    const auto b = bunny.Bounds();
    const Vec3 c{ (b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2 };
    const Camera front = test::TopCamera(c, 0.6 * (b[3] - b[2]));
    const double bounds[6] = { b[0], b[1], b[2], b[3], b[4], b[5] };
    const CutResult cut =
      CutSolids({ &bunny }, SweptStrokeSurface(Wavy(front, b, 0.06, 0.12), bounds));
    AddPieces(bunnyView, cut, { 0.0, 0.25 * (b[3] - b[2]), 0.0 });
    bunnyView->GetActiveCamera()->SetFocalPoint(c[0], c[1] + 0.1 * (b[3] - b[2]), c[2]);
    bunnyView->GetActiveCamera()->SetPosition(c[0] + 0.2, c[1] + 0.35, c[2] + 0.35);
    bunnyView->ResetCamera();
    bunnyView->GetActiveCamera()->Zoom(1.3);
  }
  window->AddRenderer(bunnyView);

  // A torus cut through its hole: each half has two discs as its cap.
  {
    const SolidMesh torus = SolidMesh::FromIndexedMesh(test::Torus(1.0, 0.35, 96, 48), "torus");
    const Camera top = test::TopCamera({ 0, 0, 0 }, 2);
    const double bounds[6] = { -1.4, 1.4, -1.4, 1.4, -0.4, 0.4 };
    const CutResult cut = CutSolids(
      { &torus }, SweptStrokeSurface(test::WorldLineStroke(top, 0.1, -1.5, -0.1, 1.5), bounds));
    auto view = View(1.0 / 3, 2.0 / 3);
    AddPieces(view, cut, { -0.6, 0.0, 0.0 });
    view->GetActiveCamera()->SetPosition(3, -4, 3.5);
    view->GetActiveCamera()->SetViewUp(0, 0, 1);
    view->ResetCamera();
    view->GetActiveCamera()->Zoom(1.2);
    window->AddRenderer(view);
  }

  // A nested egg: the yolk inside the white, cut together by one stroke.
  {
    const SolidMesh white = SolidMesh::FromIndexedMesh(test::Sphere(1.0, 48, 64), "white");
    const SolidMesh yolk =
      SolidMesh::FromIndexedMesh(test::Sphere(0.5, 32, 48, { 0.1, -0.1, 0 }), "yolk");
    const Camera top = test::TopCamera({ 0, 0, 0 }, 2);
    const double bounds[6] = { -1, 1, -1, 1, -1, 1 };
    const CutResult cut =
      CutSolids({ &white, &yolk },
                SweptStrokeSurface(test::WorldLineStroke(top, -1.2, -0.5, 1.2, 0.4), bounds));
    auto view = View(2.0 / 3, 1);
    AddPieces(view, cut, { -0.35, 0.9, 0.0 });
    view->GetActiveCamera()->SetPosition(1.5, -3, 4);
    view->ResetCamera();
    view->GetActiveCamera()->Zoom(1.3);
    window->AddRenderer(view);
  }

  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(argv[1]);
  writer->Write();
  std::cout << "wrote " << argv[1] << (bunnyPath.empty() ? " (bunny.ply not found)" : "") << "\n";
  return 0;
}
