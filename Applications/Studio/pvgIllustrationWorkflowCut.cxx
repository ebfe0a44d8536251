// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The Illustration workflow's browsing (pvgIllustrationWorkflow.h): the cut off the GUI thread,
// coarse then fine (dissertation, section 4.2; the progressive display is PVG's), the pieces
// with their caps textured by the section, the opening animation, picking on the section.
#include "pvgIllustrationWorkflow.h"

#include "pvgCamera.h"
#include "pvgError.h"
#include "pvgIllustrationPanel.h"
#include "pvgStudioKit.h"
#include "vtkPVGStroke.h"

#include <QApplication>

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkTexture.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(pvg::IllustrationStyle);

namespace pvg
{
void IllustrationStyle::OnRightButtonDown()
{
  if (!this->Interactor || this->Drawing || this->State != VTKIS_NONE)
  {
    return;
  }
  const int* position = this->Interactor->GetEventPosition();
  if (!this->OnModel || this->OnModel(position[0], position[1]))
  {
    this->Superclass::OnRightButtonDown(); // on the model: rotate
    return;
  }
  this->FindPokedRenderer(position[0], position[1]);
  if (!this->CurrentRenderer)
  {
    return;
  }
  this->GrabFocus(this->EventCallbackCommand);
  this->StartPan(); // elsewhere: translate
}

void IllustrationStyle::OnRightButtonUp()
{
  if (this->State == VTKIS_PAN)
  {
    this->EndPan();
    if (this->Interactor)
    {
      this->ReleaseFocus();
    }
    return;
  }
  this->Superclass::OnRightButtonUp();
}

namespace
{
unsigned char Byte(float v)
{
  return static_cast<unsigned char>(std::clamp(std::lround(v), 0L, 255L));
}

vtkSmartPointer<vtkImageData> SectionTexture(const IllustrationSection& s)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(s.Width, s.Height, 1);
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(static_cast<vtkIdType>(s.Width) * s.Height);
  for (std::size_t i = 0; i < s.Region.size(); ++i)
  {
    const unsigned char c[3] = { Byte(s.Colour.Values[3 * i]), Byte(s.Colour.Values[3 * i + 1]),
                                 Byte(s.Colour.Values[3 * i + 2]) };
    rgb->SetTypedTuple(static_cast<vtkIdType>(i), c);
  }
  image->GetPointData()->SetScalars(rgb);
  return image;
}

double EaseInOut(double t)
{
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

double ModelSize(const IllustrationModel& model)
{
  const auto b = model.Bounds();
  return std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4] });
}
}

/// One piece's actor: its surface in the region's mean colour; with `caps`, its caps as a
/// second actor (textured with the section by updateSectionTexture), or nullptr without any.
vtkSmartPointer<vtkActor> IllustrationWorkflow::PieceActor(const CutPiece& piece,
                                                           vtkSmartPointer<vtkActor>* caps)
{
  const IllustrationRegion& region = this->Bundle->Model.Regions[piece.Source];
  const IndexedMesh mesh = piece.Solid.ToIndexedMesh();
  vtkNew<vtkPoints> points;
  for (const Vec3& p : mesh.Points)
  {
    points->InsertNextPoint(p.data());
  }
  vtkNew<vtkCellArray> surface, cap;
  for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    const auto& tri = mesh.Triangles[t];
    const vtkIdType ids[3] = { tri[0], tri[1], tri[2] };
    const bool isCap = !mesh.Patches.empty() && mesh.Patches[t] == CapPatch;
    (isCap ? cap : surface)->InsertNextCell(3, ids);
  }
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetPolys(surface);
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(data);
  normals->SetFeatureAngle(60);
  normals->Update();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(normals->GetOutput());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  const auto colour = ReferenceMeanColour(region.Texture);
  actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
  actor->GetProperty()->SetSpecular(0.2);
  if (caps)
  {
    *caps = nullptr;
    if (cap->GetNumberOfCells() > 0)
    {
      vtkNew<vtkPolyData> capData;
      capData->SetPoints(points);
      capData->SetPolys(cap);
      vtkNew<vtkPolyDataMapper> capMapper;
      capMapper->SetInputData(capData);
      *caps = vtkSmartPointer<vtkActor>::New();
      (*caps)->SetMapper(capMapper);
      (*caps)->GetProperty()->SetAmbient(0.35);
      (*caps)->GetProperty()->SetDiffuse(0.65);
      this->Caps.push_back(*caps);
    }
  }
  return actor;
}

/// A cut: the pieces and the coarse section in the background, then the fine level.
bool IllustrationWorkflow::cut(const Stroke& stroke, QString* error, bool record)
{
  if (!this->Bundle)
  {
    return this->fail(this->Problem.isEmpty()
                        ? QStringLiteral("Illustration: the model is not ready yet")
                        : this->Problem,
                      error);
  }
  if (!this->synchronous() && this->busy())
  {
    return this->fail(QStringLiteral("Illustration: still working on the last cut or edit"), error);
  }
  this->Released.start();
  this->Times = IllustrationTimes{};
  const unsigned generation = ++this->Generation;
  auto bundle = this->Bundle;
  auto result = std::make_shared<std::shared_ptr<IllustrationCut>>();
  auto problem = std::make_shared<std::string>();
  bool ok = true;
  const bool sync = this->synchronous() && !this->Worker.joinable(); // done runs before return
  this->status(QStringLiteral("Cutting..."));
  this->runInBackground(
    [bundle, stroke, result, problem]() {
      try
      {
        // The coarse preview first; without one (a batch run), the fine level at once.
        const PreparedIllustration& first = bundle->Coarse ? *bundle->Coarse : *bundle->Fine;
        *result = std::make_shared<IllustrationCut>(CutIllustration(first, stroke, "stroke"));
      }
      catch (const std::exception& e)
      {
        *problem = OneLine(e.what());
      }
    },
    [this, bundle, stroke, result, problem, generation, error, &ok, sync, record]() {
      if (generation != this->Generation || bundle != this->Bundle)
      {
        return;
      }
      if (!problem->empty())
      {
        const QString message =
          QStringLiteral("Illustration: %1").arg(QString::fromStdString(*problem));
        this->fail(message, sync ? error : nullptr);
        if (sync)
        {
          ok = false; // `ok` lives on while done runs inside runInBackground
        }
        return;
      }
      this->Cut = *result;
      this->Fine.reset();
      this->TurnToSection = record; // a new cut, not the same one of an edited model
      this->CutStroke = stroke;
      if (record)
      {
        IllustrationAction action;
        action.Op = "cut";
        action.Cut = stroke;
        this->Record.Actions.push_back(action);
      }
      this->showCut(this->Released.nsecsElapsed() / 1e6);
      auto cut = this->Cut;
      if (cut->Section.Level == 0)
      {
        this->Fine = std::make_shared<IllustrationSection>(cut->Section);
        this->showFine(this->Released.nsecsElapsed() / 1e6);
        return;
      }
      auto fine = std::make_shared<std::shared_ptr<IllustrationSection>>();
      this->runInBackground(
        [bundle, cut, stroke, fine]() {
          *fine = std::make_shared<IllustrationSection>(
            SynthesizeSection(*bundle->Fine, *cut->Grid, stroke));
        },
        [this, generation, fine]() {
          if (generation == this->Generation && this->Cut)
          {
            this->Fine = *fine;
            this->showFine(this->Released.nsecsElapsed() / 1e6);
          }
        });
    });
  return ok;
}

/// The cut's pieces: the kept part (right of the stroke) in place, the removed part moving
/// away along the cut's normal; their caps textured with the coarse section.
void IllustrationWorkflow::showCut(double since)
{
  QElapsedTimer block;
  block.start();
  for (auto& a : this->Whole)
  {
    this->Main->RemoveActor(a);
  }
  for (auto* list : { &this->Kept, &this->Removed })
  {
    for (auto& a : *list)
    {
      this->Main->RemoveActor(a);
    }
    list->clear();
  }
  this->Caps.clear();
  const IllustrationModel& model = this->Bundle->Model;
  Vec3 normal{ 0, 0, 0 }, centre{ 0, 0, 0 };
  double area = 0.0;
  for (const CutPiece& piece : this->Cut->Cut.Pieces)
  {
    if (model.Regions[piece.Source].Parent >= 0)
    {
      continue; // inner regions lie within the outer pieces: their colours are in the section
    }
    vtkSmartPointer<vtkActor> caps;
    auto& list = piece.Side < 0 ? this->Removed : this->Kept;
    list.push_back(this->PieceActor(piece, &caps));
    if (caps)
    {
      list.push_back(caps);
    }
    if (piece.Side >= 0)
    {
      const IndexedMesh mesh = piece.Solid.ToIndexedMesh();
      for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
      {
        if (!mesh.Patches.empty() && mesh.Patches[t] == CapPatch)
        {
          const auto& tri = mesh.Triangles[t];
          const Vec3 &a = mesh.Points[tri[0]], &b = mesh.Points[tri[1]], &c = mesh.Points[tri[2]];
          const Vec3 n = Cross(Sub(b, a), Sub(c, a)); // outward of the kept piece, twice the area
          normal = Add(normal, n);
          centre = Add(centre, Scale(Add(Add(a, b), c), Norm(n) / 3.0));
          area += Norm(n);
        }
      }
    }
  }
  for (auto* list : { &this->Kept, &this->Removed })
  {
    for (auto& a : *list)
    {
      this->Main->AddActor(a);
    }
  }
  const double n = Norm(normal);
  this->OpenDirection = n > 0 ? Scale(normal, 1.0 / n) : Vec3{ 0, 0, 0 };
  this->OpenDistance = 0.6 * ModelSize(model);
  this->updateSectionTexture();
  this->startOpening();
  if (this->TurnToSection && n > 0 && area > 0)
  {
    // Face the kept part's section from the side of the removed part, tilted back towards the
    // view the stroke was drawn in, so that the cap, the outside and the opened part all show.
    vtkCamera* camera = this->Main->GetActiveCamera();
    Vec3 view, up;
    camera->GetDirectionOfProjection(view.data());
    camera->GetViewUp(up.data());
    centre = Scale(centre, 1.0 / area);
    const Vec3 towards = Normalized(Add(Scale(this->OpenDirection, 0.6), Scale(view, -0.8)));
    vtkNew<vtkCamera> target;
    target->DeepCopy(camera);
    target->SetFocalPoint(centre.data());
    target->SetPosition(Add(centre, Scale(towards, camera->GetDistance())).data());
    target->SetViewUp(up.data());
    target->OrthogonalizeViewUp();
    target->SetParallelScale(camera->GetParallelScale() * 1.15);
    this->Turn->start(camera, target, this->synchronous() || !this->Animate ? 0.0 : 0.5);
  }
  if (this->Cut->Section.Level > 0)
  {
    this->Times.CoarseShownMs = since; // a batch run has no preview: the fine level at once
  }
  this->Times.LongestBlockMs = std::max(this->Times.LongestBlockMs, block.nsecsElapsed() / 1e6);
  const IllustrationSection& s = this->Cut->Section;
  this->status(QStringLiteral("Cut: %1 pieces; section %2 x %3 (coarse preview) after %4 ms, "
                              "fine level being synthesized...")
                 .arg(this->Cut->Cut.Pieces.size())
                 .arg(this->Cut->Grid->Width())
                 .arg(this->Cut->Grid->Height())
                 .arg(since, 0, 'f', 0));
  (void)s;
  this->updatePanel();
  this->render();
}

void IllustrationWorkflow::showFine(double since)
{
  QElapsedTimer block;
  block.start();
  this->updateSectionTexture();
  this->Times.FineShownMs = since;
  this->Times.LongestBlockMs = std::max(this->Times.LongestBlockMs, block.nsecsElapsed() / 1e6);
  const QString coarse = this->Times.CoarseShownMs >= 0
    ? QStringLiteral("coarse after %1 ms, ").arg(this->Times.CoarseShownMs, 0, 'f', 0)
    : QString();
  this->status(QStringLiteral("Section %1 x %2: %3fine after %4 ms (click the section to select "
                              "a region, empty space to close)")
                 .arg(this->Fine->Width)
                 .arg(this->Fine->Height)
                 .arg(coarse)
                 .arg(since, 0, 'f', 0));
  this->updatePanel();
  this->render();
}

/// The caps' texture: the section shown (coarse, then fine), mapped through the grid.
void IllustrationWorkflow::updateSectionTexture()
{
  const IllustrationSection* s = this->section();
  if (!s || !this->Cut)
  {
    return;
  }
  const double scale = 1 << s->Level;
  vtkNew<vtkTexture> texture;
  texture->SetInputData(SectionTexture(*s));
  texture->InterpolateOff();
  for (auto* list : { &this->Kept, &this->Removed })
  {
    for (auto& actor : *list)
    {
      if (!this->isCaps(actor))
      {
        continue;
      }
      auto* data = vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput());
      vtkNew<vtkFloatArray> tcoords;
      tcoords->SetNumberOfComponents(2);
      tcoords->SetNumberOfTuples(data->GetNumberOfPoints());
      for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
      {
        Vec3 p;
        data->GetPoint(i, p.data());
        const auto uv = this->Cut->Grid->ParameterOf(p);
        tcoords->SetTuple2(i, uv[0] / (s->Width * scale), uv[1] / (s->Height * scale));
      }
      data->GetPointData()->SetTCoords(tcoords);
      data->Modified();
      actor->SetTexture(texture);
    }
  }
}

void IllustrationWorkflow::startOpening()
{
  this->OpenClock.start();
  if (!this->Animate || this->synchronous())
  {
    for (auto& a : this->Removed)
    {
      a->SetPosition(Scale(this->OpenDirection, this->OpenDistance).data());
    }
    return;
  }
  this->OpenTimer.start();
}

/// Half a second, ease in and out: the removed part slides away along the cut's normal.
void IllustrationWorkflow::stepOpening()
{
  const double t = EaseInOut(this->OpenClock.elapsed() / 500.0);
  for (auto& a : this->Removed)
  {
    a->SetPosition(Scale(this->OpenDirection, t * this->OpenDistance).data());
  }
  if (t >= 1.0)
  {
    this->OpenTimer.stop();
  }
  this->render();
}

/// Back to the whole model.
void IllustrationWorkflow::close()
{
  ++this->Generation; // a cut still running is dropped
  this->OpenTimer.stop();
  for (auto* list : { &this->Kept, &this->Removed })
  {
    for (auto& a : *list)
    {
      this->Main->RemoveActor(a);
    }
    list->clear();
  }
  this->Caps.clear();
  this->Cut.reset();
  this->Fine.reset();
  for (auto& a : this->Whole)
  {
    this->Main->AddActor(a);
  }
  this->updatePanel();
  this->render();
}

/// The whole model: the top-level regions' surfaces (the inner ones lie inside them).
void IllustrationWorkflow::showModel()
{
  const bool wasOpen = this->Cut != nullptr;
  if (wasOpen)
  {
    this->close();
  }
  for (auto& a : this->Whole)
  {
    this->Main->RemoveActor(a);
  }
  this->Whole.clear();
  const bool firstModel = !this->CameraPlaced;
  this->CameraPlaced = true;
  for (std::size_t r = 0; r < this->Bundle->Model.Regions.size(); ++r)
  {
    const IllustrationRegion& region = this->Bundle->Model.Regions[r];
    if (region.Parent >= 0)
    {
      continue;
    }
    CutPiece whole;
    whole.Solid = region.Solid;
    whole.Source = r;
    auto actor = this->PieceActor(whole, nullptr);
    this->Whole.push_back(actor);
    this->Main->AddActor(actor);
  }
  if (firstModel || this->Host)
  {
    vtkCamera* camera = this->Main->GetActiveCamera();
    if (firstModel)
    {
      camera->SetPosition(0, 0, 10);
      camera->SetFocalPoint(0, 0, 0);
      camera->SetViewUp(0, 1, 0);
      camera->ParallelProjectionOn();
      this->Main->ResetCamera();
    }
  }
  this->updatePanel();
  this->render();
}

}
