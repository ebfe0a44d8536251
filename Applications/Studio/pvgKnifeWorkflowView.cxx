// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// What the Knife workflow draws: the pieces, the blade, the orienting plane, the preview
// curve under the moving knife, the freeform stroke being drawn, the game's target as a ghost,
// and the part thrown away sliding off (see pvgKnifeWorkflow.h).
#include "pvgKnifeWorkflow.h"

#include "pvgKnifePieces.h"
#include "pvgPolyDataMesh.h"

#include <QElapsedTimer>
#include <QTimer>

#include <vtkCellArray.h>
#include <vtkLookupTable.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>

#include <algorithm>

namespace pvg
{
namespace
{
vtkPolyDataMapper* MapperOf(vtkActor* actor)
{
  return vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
}

/// Surface green, caps orange: the colours of `pvg knife --png`.
void ColourByCap(vtkPolyDataMapper* mapper)
{
  vtkNew<vtkLookupTable> colours;
  colours->SetNumberOfTableValues(2);
  colours->SetTableRange(0.0, 1.0);
  colours->SetTableValue(0, 0.55, 0.74, 0.45);
  colours->SetTableValue(1, 0.95, 0.58, 0.22);
  colours->Build();
  mapper->SetLookupTable(colours);
  mapper->SetColorModeToMapScalars(); // Cap is unsigned char: not colours themselves
  mapper->SetScalarModeToUseCellFieldData();
  mapper->SelectColorArray(arrays::Cap);
  mapper->SetScalarRange(0.0, 1.0);
  mapper->ScalarVisibilityOn();
}

/// A box from corner c along the three edges a, b, d (world vectors).
void Box(const Vec3& c, const Vec3& a, const Vec3& b, const Vec3& d, vtkPolyData* out)
{
  vtkNew<vtkPoints> points;
  for (int k = 0; k < 8; ++k)
  {
    Vec3 p = c;
    p = (k & 1) ? Add(p, a) : p;
    p = (k & 2) ? Add(p, b) : p;
    p = (k & 4) ? Add(p, d) : p;
    points->InsertNextPoint(p[0], p[1], p[2]);
  }
  const vtkIdType faces[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 },
                                  { 2, 6, 7, 3 }, { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
  vtkNew<vtkCellArray> polys;
  for (const auto& f : faces)
  {
    polys->InsertNextCell(4, f);
  }
  out->SetPoints(points);
  out->SetPolys(polys);
}
}

void KnifeWorkflow::setUpActors()
{
  for (vtkActor* actor : { this->Kept.Get(), this->Gone.Get(), this->Blade.Get(),
                           this->Plane.Get(), this->Curve.Get(), this->Ghost.Get() })
  {
    vtkNew<vtkPolyDataMapper> mapper;
    vtkNew<vtkPolyData> empty;
    mapper->SetInputData(empty);
    mapper->ScalarVisibilityOff();
    actor->SetMapper(mapper);
    this->Main->AddActor(actor);
  }
  ColourByCap(MapperOf(this->Kept));
  ColourByCap(MapperOf(this->Gone));
  this->Kept->GetProperty()->SetSpecular(0.2);
  this->Gone->PickableOff();
  this->Gone->VisibilityOff();
  this->Blade->GetProperty()->SetColor(0.78, 0.80, 0.84);
  this->Blade->GetProperty()->SetSpecular(0.8);
  this->Blade->GetProperty()->SetSpecularPower(60.0);
  this->Blade->PickableOff();
  this->Blade->VisibilityOff();
  this->Plane->GetProperty()->SetColor(0.30, 0.45, 0.90);
  this->Plane->GetProperty()->SetOpacity(0.3);
  this->Plane->PickableOff();
  this->Plane->VisibilityOff();
  // The preview curve lies on the surface: the surface is pushed back a little for it.
  MapperOf(this->Kept)->SetRelativeCoincidentTopologyPolygonOffsetParameters(1.0, 1.0);
  this->Curve->GetProperty()->SetColor(0.85, 0.10, 0.10);
  this->Curve->GetProperty()->SetLineWidth(3.0);
  this->Curve->GetProperty()->LightingOff();
  this->Curve->PickableOff();
  this->Curve->VisibilityOff();
  this->Ghost->GetProperty()->SetColor(0.35, 0.55, 0.95);
  this->Ghost->GetProperty()->SetOpacity(0.25);
  this->Ghost->PickableOff();
  this->Ghost->VisibilityOff();
  vtkNew<vtkPolyDataMapper2D> strokeMapper;
  strokeMapper->SetInputData(vtkNew<vtkPolyData>());
  this->StrokeLine->SetMapper(strokeMapper);
  this->StrokeLine->GetProperty()->SetColor(0.85, 0.10, 0.10);
  this->StrokeLine->GetProperty()->SetLineWidth(2.0);
  this->StrokeLine->VisibilityOff();
  this->Main->AddActor2D(this->StrokeLine);
}

/// The kept pieces (with the flap as turned); the pieces thrown away by the last cut slide
/// off along the direction from the kept part to them and fade out, then are dropped.
void KnifeWorkflow::showPieces(bool animateDiscarded)
{
  vtkNew<vtkPolyData> kept;
  KnifePiecesToPolyData(this->Shown, true, kept);
  MapperOf(this->Kept)->SetInputData(kept);
  std::size_t discarded = 0;
  KnifeOutcome fresh;
  for (const KnifePiece& piece : this->Shown.Pieces)
  {
    if (!piece.Kept && discarded++ >= this->ShownDiscarded)
    {
      fresh.Pieces.push_back(piece);
    }
  }
  this->ShownDiscarded = discarded;
  if (fresh.Pieces.empty() || !animateDiscarded)
  {
    this->Gone->VisibilityOff();
    return;
  }
  vtkNew<vtkPolyData> gone;
  KnifePiecesToPolyData(fresh, false, gone);
  MapperOf(this->Gone)->SetInputData(gone);
  this->animateAway();
}

void KnifeWorkflow::animateAway()
{
  double keptCentre[3] = { 0, 0, 0 }, goneCentre[3] = { 0, 0, 0 };
  vtkPolyData* kept = MapperOf(this->Kept)->GetInput();
  vtkPolyData* gone = MapperOf(this->Gone)->GetInput();
  if (kept->GetNumberOfPoints() > 0)
  {
    kept->GetCenter(keptCentre);
  }
  gone->GetCenter(goneCentre);
  Vec3 away{ goneCentre[0] - keptCentre[0], goneCentre[1] - keptCentre[1],
             goneCentre[2] - keptCentre[2] };
  const double length = Norm(away);
  away = length > 0.0 ? Scale(away, 1.0 / length) : Vec3{ 0.0, 1.0, 0.0 };
  this->Gone->SetPosition(0.0, 0.0, 0.0);
  this->Gone->GetProperty()->SetOpacity(0.7);
  this->Gone->VisibilityOn();
  this->FadeStep = 0.0;
  if (!this->Fade)
  {
    this->Fade = new QTimer();
    this->Fade->setInterval(30);
  }
  this->Fade->disconnect();
  QObject::connect(this->Fade, &QTimer::timeout, [this, away]() {
    this->FadeStep += 1.0 / 20.0; // 20 steps of 30 ms: 0.6 s
    if (this->FadeStep >= 1.0)
    {
      this->Fade->stop();
      this->Gone->VisibilityOff();
      MapperOf(this->Gone)->SetInputData(vtkNew<vtkPolyData>());
    }
    else
    {
      const double s = this->FadeStep * this->FadeStep * 0.4 * this->Size;
      this->Gone->SetPosition(away[0] * s, away[1] * s, away[2] * s);
      this->Gone->GetProperty()->SetOpacity(0.7 * (1.0 - this->FadeStep));
    }
    this->render();
  });
  this->Fade->start();
}

/// The blade while a knife is put; the translucent x-y plane while it is oriented.
void KnifeWorkflow::showKnife()
{
  this->Blade->VisibilityOff();
  this->Plane->VisibilityOff();
  if (!this->Live)
  {
    this->Curve->VisibilityOff();
    return;
  }
  const KnifeGestures::Phase now = this->Live->Now();
  const double L = 0.6 * this->Size;
  if (now == KnifeGestures::Phase::Orienting)
  {
    const auto& events = this->Style->GetScript().Events;
    if (events.empty())
    {
      return;
    }
    const KnifeFrame f = this->Live->OrientingFrame(events.back().X, events.back().Y);
    const Vec3 corner = Sub(f.Origin, Add(Scale(f.X, 0.5 * L), Scale(f.Y, 0.5 * L)));
    vtkNew<vtkPolyData> plane;
    Box(corner, Scale(f.X, L), Scale(f.Y, L), Scale(f.Z, 1e-4 * this->Size), plane);
    MapperOf(this->Plane)->SetInputData(plane);
    this->Plane->VisibilityOn();
    return;
  }
  const KnifePath* path = this->Live->Path();
  if (!path)
  {
    this->Curve->VisibilityOff();
    return;
  }
  if (now == KnifeGestures::Phase::Put || now == KnifeGestures::Phase::Moving)
  {
    this->showPreview(*path);
  }
  else
  {
    this->Curve->VisibilityOff();
  }
  // The blade: its edge along x through the blade's point, its body behind it (-y), thin.
  const KnifeFrame& f = path->Frame();
  const Point2 b = path->Traced().back();
  const Vec3 edge = f.ToWorld(0.0, b[0], b[1]);
  const double width = 0.12 * this->Size, thick = 0.004 * this->Size;
  const Vec3 corner = Sub(Sub(edge, Scale(f.X, 0.5 * L)), Add(Scale(f.Y, width), Scale(f.Z, 0.5 * thick)));
  vtkNew<vtkPolyData> blade;
  Box(corner, Scale(f.X, L), Scale(f.Y, width), Scale(f.Z, thick), blade);
  MapperOf(this->Blade)->SetInputData(blade);
  this->Blade->VisibilityOn();
}
}

namespace pvg
{
/**
 * The preview curve (pvg::KnifePreview): where the surface swept along the path the release
 * would finish (pvg::KnifePath::Finished: what was traced plus the finishing rule) meets the
 * model. The model's vertices are put in the knife's frame once per put; each move then
 * finishes the path and clips it against the triangles it reaches. Timed per move.
 */
void KnifeWorkflow::showPreview(const KnifePath& path)
{
  QElapsedTimer timer;
  timer.start();
  const KnifeFrame& f = path.Frame();
  if (!this->Previewer || this->PreviewLive != this->Live.get() ||
      this->PreviewCuts != this->Live->NumberOfCuts() || this->PreviewOrigin != f.Origin)
  {
    this->Previewer = std::make_unique<KnifePreview>(this->Live->ModelMesh(), f);
    this->PreviewLive = this->Live.get();
    this->PreviewCuts = this->Live->NumberOfCuts();
    this->PreviewOrigin = f.Origin;
  }
  const std::vector<std::array<Vec3, 2>> segments = this->Previewer->Section(path.Finished());
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  points->Allocate(static_cast<vtkIdType>(2 * segments.size()));
  for (const auto& s : segments)
  {
    const vtkIdType ids[2] = { points->InsertNextPoint(s[0].data()),
                               points->InsertNextPoint(s[1].data()) };
    lines->InsertNextCell(2, ids);
  }
  vtkNew<vtkPolyData> curve;
  curve->SetPoints(points);
  curve->SetLines(lines);
  MapperOf(this->Curve)->SetInputData(curve);
  this->Curve->SetVisibility(!segments.empty());
  this->PreviewMs.push_back(timer.nsecsElapsed() * 1e-6);
}

/// The freeform stroke while it is drawn (display pixels, over the view).
void KnifeWorkflow::showStroke()
{
  const bool drawing = this->Style->IsDrawingStroke();
  this->StrokeLine->SetVisibility(drawing);
  if (!drawing)
  {
    return;
  }
  const Polyline2& stroke = this->Style->GetStroke().Points;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> line;
  line->InsertNextCell(static_cast<vtkIdType>(stroke.size()));
  for (const Point2& p : stroke)
  {
    line->InsertCellPoint(points->InsertNextPoint(p[0], p[1], 0.0));
  }
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetLines(line);
  vtkPolyDataMapper2D::SafeDownCast(this->StrokeLine->GetMapper())->SetInputData(data);
}

/// The game's target as a translucent ghost.
void KnifeWorkflow::showTarget()
{
  if (!this->Target)
  {
    this->Ghost->VisibilityOff();
    return;
  }
  vtkNew<vtkPolyData> ghost;
  IndexedMeshToPolyData(this->Target->ToIndexedMesh(), ghost);
  MapperOf(this->Ghost)->SetInputData(ghost);
  MapperOf(this->Ghost)->ScalarVisibilityOff();
  this->Ghost->VisibilityOn();
}
}
