// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The Illustration workflow's display of what is being modeled (pvgIllustrationWorkflow.h): the
// selected region's guidance drawn on the model, the panel's state, and the panel's buttons.
#include "pvgIllustrationWorkflow.h"

#include "pvgError.h"
#include "pvgIllustrationPanel.h"
#include "pvgStudioKit.h"

#include <QComboBox>
#include <QFileInfo>
#include <QMessageBox>
#include <QPushButton>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkUnsignedCharArray.h>

namespace pvg
{
namespace
{
using json = nlohmann::json;

Polyline2 ReadPoints2(const json& value)
{
  Polyline2 out;
  if (value.is_array())
  {
    for (const json& p : value)
    {
      if (p.is_array() && p.size() == 2 && p[0].is_number() && p[1].is_number())
      {
        out.push_back({ p[0].get<double>(), p[1].get<double>() });
      }
    }
  }
  return out;
}

QString BoundText(const json& texture, const char* key)
{
  if (!texture.contains(key) || !texture[key].is_object())
  {
    return QStringLiteral("not set");
  }
  const json& b = texture[key];
  if (b.contains("surface") && b["surface"].is_string())
  {
    return QStringLiteral("the surface of %1").arg(QString::fromStdString(b["surface"].get<std::string>()));
  }
  if (b.contains("polyline") && b["polyline"].is_array())
  {
    return QStringLiteral("a polyline of %1 points").arg(b["polyline"].size());
  }
  return QStringLiteral("?");
}
}

/// The selected region's guidance on the model: bounds drawn as polylines (upper green, lower
/// blue) and flow arrows (orange, with a short head), above the pieces.
void IllustrationWorkflow::showMarks()
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  auto add = [&](const std::vector<Vec3>& line, const unsigned char rgb[3]) {
    std::vector<vtkIdType> ids;
    for (const Vec3& p : line)
    {
      ids.push_back(points->InsertNextPoint(p.data()));
    }
    lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    colours->InsertNextTypedTuple(rgb);
  };
  QString ignored;
  const json* texture =
    this->Selected.isEmpty() ? nullptr : this->regionTexture(this->Selected.toStdString(), &ignored);
  if (texture)
  {
    const unsigned char upper[3] = { 40, 200, 60 }, lower[3] = { 40, 90, 230 }, arrow[3] = { 255, 140, 0 };
    for (const char* key : { "upper", "lower" })
    {
      const json& b = texture->value(key, json());
      if (b.is_object() && b.contains("polyline") && b["polyline"].is_array())
      {
        std::vector<Vec3> line;
        for (const json& p : b["polyline"])
        {
          if (p.is_array() && p.size() == 3)
          {
            line.push_back({ p[0].get<double>(), p[1].get<double>(), p[2].get<double>() });
          }
        }
        if (line.size() >= 2)
        {
          add(line, std::string(key) == "upper" ? upper : lower);
        }
      }
    }
    const json& arrows = texture->value("arrows", json());
    for (const json& a : arrows.is_array() ? arrows : json::array())
    {
      if (!a.contains("at") || !a.contains("direction"))
      {
        continue;
      }
      const Vec3 at{ a["at"][0].get<double>(), a["at"][1].get<double>(), a["at"][2].get<double>() };
      const Vec3 d{ a["direction"][0].get<double>(), a["direction"][1].get<double>(),
                    a["direction"][2].get<double>() };
      const Vec3 tip = Add(at, d);
      // A head: two short strokes back from the tip, across the arrow.
      Vec3 side = Cross(d, Vec3{ 0, 0, 1 });
      if (Norm(side) < 1e-9 * Norm(d))
      {
        side = Cross(d, Vec3{ 0, 1, 0 });
      }
      side = Scale(Normalized(side), 0.15 * Norm(d));
      const Vec3 back = Sub(tip, Scale(d, 0.25));
      add({ at, tip }, arrow);
      add({ Add(back, side), tip, Sub(back, side) }, arrow);
    }
  }
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetLines(lines);
  data->GetCellData()->SetScalars(colours);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  // Drawn on the section or the surface: pulled towards the viewer so the face does not hide
  // them (VTK's coincident topology offset for lines).
  mapper->SetRelativeCoincidentTopologyLineOffsetParameters(0.0, -66000.0);
  this->Marks->SetMapper(mapper);
  this->Marks->GetProperty()->SetLineWidth(3.0);
  this->Marks->GetProperty()->LightingOff();
  this->Marks->PickableOff();
  this->Marks->SetVisibility(lines->GetNumberOfCells() > 0);
  if (!this->Main->HasViewProp(this->Marks))
  {
    this->Main->AddActor(this->Marks);
  }
}

void IllustrationWorkflow::updatePanel()
{
  this->showMarks();
  if (!this->Panel)
  {
    return;
  }
  IllustrationPanelState state;
  state.Model = this->ModelPath.isEmpty() ? QStringLiteral("none") : QFileInfo(this->ModelPath).fileName();
  if (this->Bundle)
  {
    state.Model += QStringLiteral(": %1 regions, %2 kB on disk")
                     .arg(this->Bundle->Model.Regions.size())
                     .arg(this->Bundle->Model.BytesOnDisk / 1024);
  }
  state.Problem = this->Preparing ? QStringLiteral("preparing...") : this->Problem;
  state.Unsaved = this->ModelChanged;
  if (const IllustrationSection* s = this->section())
  {
    QStringList regions;
    for (const RegionSectionReport& r : s->Reports)
    {
      regions << QStringLiteral("%1 %2 px").arg(QString::fromStdString(r.Name)).arg(r.Pixels);
    }
    state.Section = QStringLiteral("%1 x %2 (%3): %4")
                      .arg(s->Width)
                      .arg(s->Height)
                      .arg(s->Level == 0 ? QStringLiteral("fine") : QStringLiteral("coarse"))
                      .arg(regions.join(QStringLiteral(", ")));
    if (this->Times.CoarseShownMs >= 0)
    {
      state.Times = QStringLiteral("coarse shown %1 ms after release, fine %2")
                      .arg(this->Times.CoarseShownMs, 0, 'f', 0)
                      .arg(this->Times.FineShownMs >= 0
                             ? QStringLiteral("%1 ms").arg(this->Times.FineShownMs, 0, 'f', 0)
                             : QStringLiteral("being synthesized"));
    }
    else if (this->Times.FineShownMs >= 0)
    {
      state.Times = QStringLiteral("shown %1 ms after the cut began (no preview in batch runs)")
                      .arg(this->Times.FineShownMs, 0, 'f', 0);
    }
  }
  state.Actions = static_cast<int>(this->Record.Actions.size());
  state.Region = this->Selected;
  QString ignored;
  const json* texture = this->Selected.isEmpty() ? nullptr
                                                 : this->regionTexture(this->Selected.toStdString(), &ignored);
  if (texture)
  {
    const json& t = *texture;
    state.Type = QString::fromStdString(t.value("type", std::string("isotropic")));
    state.Image = QString::fromStdString(t.value("image", std::string()));
    if (t.contains("rect") && t["rect"].is_array() && t["rect"].size() == 4)
    {
      for (int k = 0; k < 4; ++k)
      {
        state.Rect[k] = t["rect"][k].is_number() ? t["rect"][k].get<int>() : 0;
      }
      state.HasRect = true;
    }
    state.ImageUpper = ReadPoints2(t.value("image_upper", json()));
    state.ImageLower = ReadPoints2(t.value("image_lower", json()));
    state.Upper = BoundText(t, "upper");
    state.Lower = BoundText(t, "lower");
    state.Arrows = t.contains("arrows") && t["arrows"].is_array() ? static_cast<int>(t["arrows"].size()) : 0;
    try
    {
      if (!state.Image.isEmpty())
      {
        state.Picture = this->panelImage(state.Image.toStdString());
      }
    }
    catch (const std::exception&)
    {
    }
  }
  this->Panel->showState(state);
}

void IllustrationWorkflow::connectPanel(IllustrationPanel* panel)
{
  auto region = [this]() { return this->Selected.toStdString(); };
  QObject::connect(panel->StrokeMode, QOverload<int>::of(&QComboBox::activated), panel,
                   [this](int index) { this->StrokeMode = static_cast<IllustrationStrokeMode>(index); });
  QObject::connect(panel->TypeBox, QOverload<int>::of(&QComboBox::activated), panel,
                   [this, region, panel](int) {
                     IllustrationAction a;
                     a.Op = "type";
                     a.Region = region();
                     a.Type = panel->TypeBox->currentText().toStdString();
                     this->apply(a, nullptr);
                   });
  // The region's reference image, from Open image or an image file dropped on the picture.
  auto useImage = [this, region](const QString& path) {
    IllustrationAction a;
    a.Op = "image";
    a.Region = region();
    a.Image = path.toStdString();
    this->apply(a, nullptr);
  };
  QObject::connect(panel->ImageButton, &QPushButton::clicked, panel, [this, useImage]() {
    if (!this->Host || this->Selected.isEmpty())
    {
      this->status(QStringLiteral("Select a region first (click it on the section)"));
      return;
    }
    const QString path = AskOpenPath(*this->Host, QStringLiteral("Reference image"),
                                     QStringLiteral("Images (*.png *.pat);;All files (*)"));
    if (!path.isEmpty())
    {
      useImage(path);
    }
  });
  panel->Picture->onImageDropped = [this, useImage](const QString& path) {
    if (this->Selected.isEmpty())
    {
      this->status(QStringLiteral("Select a region first (click it on the section)"));
      return;
    }
    useImage(path);
  };
  panel->Picture->onRectangle = [this, region](const QRect& r) {
    IllustrationAction a;
    a.Op = "rect";
    a.Region = region();
    a.Rect = { r.left(), r.top(), r.left() + r.width(), r.top() + r.height() };
    this->apply(a, nullptr);
  };
  panel->Picture->onStroke = [this, region](const Polyline2& points, bool upper) {
    IllustrationAction a;
    a.Op = "image_bound";
    a.Region = region();
    a.Bound = upper ? "upper" : "lower";
    a.ImagePoints = points;
    this->apply(a, nullptr);
  };
  QObject::connect(panel->CubeButton, &QPushButton::clicked, panel,
                   [this]() { this->showReferenceCube(); });
  QObject::connect(panel->SaveButton, &QPushButton::clicked, panel, [this]() {
    if (!this->Host)
    {
      return;
    }
    const QString path = AskSavePath(*this->Host, QStringLiteral("Save model"),
                                     QStringLiteral("PVG illustration model (*.json)"));
    IllustrationAction a;
    a.Op = "save";
    a.Path = path.toStdString();
    QString error;
    if (!path.isEmpty() && !this->apply(a, &error) && error != QStringLiteral("not saved"))
    {
      QMessageBox::warning(this->Panel, QStringLiteral("Illustration"), error);
    }
  });
  QObject::connect(panel->ScriptButton, &QPushButton::clicked, panel, [this]() {
    if (!this->Host)
    {
      return;
    }
    const QString path = AskSavePath(*this->Host, QStringLiteral("Save script"),
                                     QStringLiteral("PVG illustration script (*.json)"));
    QString error;
    if (!path.isEmpty() && !this->saveScript(path, &error))
    {
      QMessageBox::warning(this->Panel, QStringLiteral("Illustration"), error);
    }
  });
}
}
