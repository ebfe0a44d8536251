// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The Illustration workflow's input (pvgIllustrationWorkflow.h): picking on the section and the
// surface, clicks (select, close, a boundary as a layered bound) and the view's strokes (a cut,
// a bound drawn on the section as a 3D polyline, a flow arrow).
#include "pvgIllustrationWorkflow.h"

#include "pvgCamera.h"
#include "vtkPVGStroke.h"

#include <vtkRenderWindowInteractor.h>

#include <algorithm>
#include <cmath>

namespace pvg
{
bool IllustrationWorkflow::pickCap(int x, int y, Vec3* point)
{
  this->Picker->InitializePickList();
  int caps = 0;
  for (auto* list : { &this->Kept, &this->Removed })
  {
    for (auto& a : *list)
    {
      if (this->isCaps(a))
      {
        this->Picker->AddPickList(a);
        ++caps;
      }
    }
  }
  if (caps == 0 || !this->Picker->Pick(x, y, 0.0, this->Main))
  {
    return false;
  }
  vtkActor* hit = this->Picker->GetActor();
  if (!hit || !this->isCaps(hit))
  {
    return false;
  }
  const double* p = this->Picker->GetPickPosition();
  const double* offset = hit->GetPosition(); // the removed part has moved away
  *point = { p[0] - offset[0], p[1] - offset[1], p[2] - offset[2] };
  return true;
}

bool IllustrationWorkflow::pickSurface(int x, int y, Vec3* point)
{
  this->Picker->InitializePickList();
  for (auto* list : { &this->Kept, &this->Removed, &this->Whole })
  {
    for (auto& a : *list)
    {
      this->Picker->AddPickList(a);
    }
  }
  if (!this->Picker->Pick(x, y, 0.0, this->Main) || !this->Picker->GetActor())
  {
    return false;
  }
  const double* p = this->Picker->GetPickPosition();
  const double* offset = this->Picker->GetActor()->GetPosition();
  *point = { p[0] - offset[0], p[1] - offset[1], p[2] - offset[2] };
  return true;
}

bool IllustrationWorkflow::sectionPixelAt(int x, int y, int* px, int* py)
{
  Vec3 p;
  if (!this->Cut || !this->pickCap(x, y, &p))
  {
    return false;
  }
  const auto uv = this->Cut->Grid->ParameterOf(p);
  const int i = static_cast<int>(std::floor(uv[0])), j = static_cast<int>(std::floor(uv[1]));
  if (i < 0 || j < 0 || i >= this->Cut->Grid->Width() || j >= this->Cut->Grid->Height())
  {
    return false;
  }
  *px = i;
  *py = j;
  return true;
}

/// The surface whose boundary on the section lies nearest a pixel (within 40 pixels): where two
/// regions meet, the inner one's surface; where a region meets the outside, its own.
int IllustrationWorkflow::nearestBoundarySurface(int px, int py)
{
  const SectionGrid& grid = *this->Cut->Grid;
  const std::vector<int>& region = grid.Regions();
  const int W = grid.Width(), H = grid.Height();
  const auto& regions = this->Bundle->Model.Regions;
  auto at = [&](int x, int y) { return region[static_cast<std::size_t>(y) * W + x]; };
  int best = -1;
  long bestDistance = 40L * 40L + 1;
  for (int y = std::max(0, py - 40); y <= std::min(H - 2, py + 40); ++y)
  {
    for (int x = std::max(0, px - 40); x <= std::min(W - 2, px + 40); ++x)
    {
      for (const auto& [nx, ny] : { std::pair<int, int>{ x + 1, y }, { x, y + 1 } })
      {
        const int a = at(x, y), b = at(nx, ny);
        if (a == b)
        {
          continue;
        }
        const long d = static_cast<long>(x - px) * (x - px) + static_cast<long>(y - py) * (y - py);
        if (d >= bestDistance)
        {
          continue;
        }
        int inner = a < 0 ? b : b < 0 ? a : (regions[a].Depth > regions[b].Depth ? a : b);
        bestDistance = d;
        best = inner;
      }
    }
  }
  return best;
}

void IllustrationWorkflow::clicked(int x, int y)
{
  if (!this->Cut)
  {
    return;
  }
  int px = 0, py = 0;
  QString error;
  if (this->sectionPixelAt(x, y, &px, &py))
  {
    const bool bound = this->StrokeMode == IllustrationStrokeMode::UpperClick ||
      this->StrokeMode == IllustrationStrokeMode::LowerClick;
    IllustrationAction action;
    if (bound)
    {
      const int surface = this->nearestBoundarySurface(px, py);
      if (surface < 0 || this->Selected.isEmpty())
      {
        this->status(this->Selected.isEmpty()
                       ? QStringLiteral("Select a region first (click it on the section)")
                       : QStringLiteral("No region boundary near the click"));
        return;
      }
      action.Op = "bound_surface";
      action.Region = this->Selected.toStdString();
      action.Bound = this->StrokeMode == IllustrationStrokeMode::UpperClick ? "upper" : "lower";
      action.Surface = this->Bundle->Model.Regions[surface].Name;
    }
    else
    {
      const int region =
        this->Cut->Grid->Regions()[static_cast<std::size_t>(py) * this->Cut->Grid->Width() + px];
      if (region < 0)
      {
        return;
      }
      action.Op = "select";
      action.Region = this->Bundle->Model.Regions[region].Name;
    }
    this->apply(action, &error);
    return;
  }
  Vec3 p;
  if (this->pickSurface(x, y, &p))
  {
    this->status(QStringLiteral("Click the section to select a region, empty space to close"));
    return;
  }
  IllustrationAction close;
  close.Op = "close";
  this->apply(close, &error);
}

void IllustrationWorkflow::strokeDrawn(const Stroke& stroke)
{
  QString error;
  IllustrationAction action;
  const IllustrationStrokeMode mode = this->Cut ? this->StrokeMode : IllustrationStrokeMode::Cut;
  if (mode == IllustrationStrokeMode::Cut || mode == IllustrationStrokeMode::UpperClick ||
      mode == IllustrationStrokeMode::LowerClick)
  {
    if (this->Cut)
    {
      this->close();
    }
    action.Op = "cut";
    action.Cut = stroke;
    this->apply(action, &error);
    this->Style->ClearStroke();
    return;
  }
  this->Style->ClearStroke();
  if (this->Selected.isEmpty())
  {
    this->status(QStringLiteral("Select a region first (click it on the section)"));
    this->render();
    return;
  }
  action.Region = this->Selected.toStdString();
  if (mode == IllustrationStrokeMode::Arrow)
  {
    Vec3 a, b;
    const Point2 &s = stroke.Points.front(), &e = stroke.Points.back();
    const auto on = [this](const Point2& q, Vec3* p) {
      const int x = static_cast<int>(std::lround(q[0])), y = static_cast<int>(std::lround(q[1]));
      return this->pickCap(x, y, p) || this->pickSurface(x, y, p);
    };
    if (!on(s, &a) || !on(e, &b) || Norm(Sub(b, a)) == 0.0)
    {
      this->status(QStringLiteral("An arrow must start and end on the section or the surface"));
      this->render();
      return;
    }
    action.Op = "arrow";
    action.Arrow.At = a;
    action.Arrow.Direction = Sub(b, a);
    this->apply(action, &error);
    return;
  }
  // A bound drawn on the section: the stroke's points that lie on it, as a 3D polyline.
  for (const Point2& q : stroke.Points)
  {
    Vec3 p;
    if (this->pickCap(static_cast<int>(std::lround(q[0])), static_cast<int>(std::lround(q[1])), &p))
    {
      if (action.Polyline.empty() || Norm(Sub(p, action.Polyline.back())) > 1e-9)
      {
        action.Polyline.push_back(p);
      }
    }
  }
  if (action.Polyline.size() < 2)
  {
    this->status(QStringLiteral("Draw the bound on the section"));
    this->render();
    return;
  }
  action.Op = "bound_polyline";
  action.Bound = mode == IllustrationStrokeMode::UpperLine ? "upper" : "lower";
  this->apply(action, &error);
}

void IllustrationWorkflow::OnStroke(vtkObject*, unsigned long, void* clientData, void*)
{
  auto* self = static_cast<IllustrationWorkflow*>(clientData);
  const Stroke stroke = self->Style->GetStroke()->GetStroke();
  double lo[2] = { 1e300, 1e300 }, hi[2] = { -1e300, -1e300 };
  for (const Point2& p : stroke.Points)
  {
    for (int a = 0; a < 2; ++a)
    {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  }
  if (stroke.Points.size() < 2 || std::max(hi[0] - lo[0], hi[1] - lo[1]) < 4.0)
  {
    // A jiggled click: handled as a click.
    self->Style->ClearStroke();
    const int x = static_cast<int>(std::lround(stroke.Points.empty() ? 0 : stroke.Points[0][0]));
    const int y = static_cast<int>(std::lround(stroke.Points.empty() ? 0 : stroke.Points[0][1]));
    QTimer::singleShot(0, &self->Receiver, [self, x, y]() { self->clicked(x, y); });
    return;
  }
  self->strokeDrawn(stroke);
}

void IllustrationWorkflow::OnInteraction(vtkObject*, unsigned long event, void* clientData, void*)
{
  auto* self = static_cast<IllustrationWorkflow*>(clientData);
  if (event == vtkCommand::StartInteractionEvent)
  {
    self->DrawingStarted = self->Style->IsDrawing();
    return;
  }
  if (self->DrawingStarted && self->Style->GetStroke()->GetNumberOfPoints() < 2 &&
      self->Style->GetInteractor())
  {
    const int* p = self->Style->GetInteractor()->GetEventPosition();
    const int x = p[0], y = p[1];
    QTimer::singleShot(0, &self->Receiver, [self, x, y]() { self->clicked(x, y); });
  }
  self->DrawingStarted = false;
}
}
