// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The Illustration workflow's modeling (pvgIllustrationWorkflow.h; dissertation, section 4.3):
// the actions that edit the model's document, its validation and preparation, saving, the
// reference cube, and the panel's state and buttons.
#include "pvgIllustrationWorkflow.h"

#include "pvgAtomicFile.h"
#include "pvgCamera.h"
#include "pvgError.h"
#include "pvgIllustrationPanel.h"
#include "pvgReferenceCube.h"
#include "pvgStudioKit.h"

#include <QApplication>
#include <QComboBox>
#include <QFileInfo>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>

#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>

namespace pvg
{
namespace
{
using json = nlohmann::json;

QString Q(const std::string& text)
{
  return QString::fromStdString(OneLine(text));
}

json Points2(const Polyline2& points)
{
  json out = json::array();
  for (const Point2& p : points)
  {
    out.push_back({ p[0], p[1] });
  }
  return out;
}

json Point3(const Vec3& p)
{
  return json::array({ p[0], p[1], p[2] });
}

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

}

json* IllustrationWorkflow::regionTexture(const std::string& region, QString* error)
{
  if (this->Document.is_object() && this->Document.contains("regions"))
  {
    for (json& r : this->Document["regions"])
    {
      if (r.value("name", std::string()) == region)
      {
        if (!r.contains("texture") || !r["texture"].is_object())
        {
          r["texture"] = json::object();
        }
        return &r["texture"];
      }
    }
  }
  Fail(error, QStringLiteral("the model has no region '%1'").arg(QString::fromStdString(region)));
  return nullptr;
}

std::array<int, 2> IllustrationWorkflow::imageSize(const std::string& spec)
{
  const QImage& image = this->panelImage(spec);
  return { image.width(), image.height() };
}

/// A reference image as the panel shows it (read once per spec). Throws pvg::InputError.
const QImage& IllustrationWorkflow::panelImage(const std::string& spec)
{
  const auto found = this->Images.find(spec);
  if (found != this->Images.end())
  {
    return found->second;
  }
  const SynthesisImage image =
    ReadModelImage(ResolveModelPath(spec, this->BaseFolder, "image", "image"));
  QImage out(image.Width, image.Height, QImage::Format_RGB888);
  for (int y = 0; y < image.Height; ++y)
  {
    for (int x = 0; x < image.Width; ++x)
    {
      const float* p = image.Pixel(x, y);
      auto c = [&](int k) {
        return std::clamp(static_cast<int>(std::lround(p[image.Channels >= 3 ? k : 0])), 0, 255);
      };
      out.setPixel(x, y, qRgb(c(0), c(1), c(2)));
    }
  }
  return this->Images.emplace(spec, out).first->second;
}

/// One action, through the same code as the mouse and the panel; recorded when it succeeds.
bool IllustrationWorkflow::apply(const IllustrationAction& action, QString* error)
{
  const std::string& op = action.Op;
  if (op == "cut")
  {
    if (this->Dirty && !this->revalidate(error))
    {
      return false;
    }
    if (this->Replaying && this->Host)
    {
      ApplyCamera(action.Cut.Camera, this->Main->GetActiveCamera()); // the view it was drawn on
    }
    if (this->Cut)
    {
      this->close();
    }
    return this->cut(action.Cut, error); // records itself once the pieces are there
  }
  if (op == "close")
  {
    this->close();
    this->status(QStringLiteral("Closed: the whole model"));
  }
  else if (op == "select")
  {
    if (!this->regionTexture(action.Region, error))
    {
      return this->fail(error ? *error : QString(), nullptr);
    }
    this->Selected = QString::fromStdString(action.Region);
    this->status(QStringLiteral("Selected %1").arg(this->Selected));
  }
  else if (op == "save")
  {
    if (!this->saveModel(QString::fromStdString(action.Path), error))
    {
      return false;
    }
  }
  else
  {
    if (!this->edit(action, error))
    {
      return this->fail(error ? *error : QString(), nullptr);
    }
    this->Selected = QString::fromStdString(action.Region);
    this->ModelChanged = true;
    this->Dirty = true;
    if (!this->synchronous())
    {
      this->Revalidation.start(); // restarted by every edit: validated once they pause
    }
  }
  this->Record.Actions.push_back(action);
  this->updatePanel();
  this->render();
  return true;
}

/// Changes the document; the model is validated later (revalidate). False when the action
/// cannot apply at all (an unknown region, an unreadable image, a rectangle outside it).
bool IllustrationWorkflow::edit(const IllustrationAction& a, QString* error)
{
  json* texture = this->regionTexture(a.Region, error);
  if (!texture)
  {
    return false;
  }
  json& t = *texture;
  try
  {
    if (a.Op == "type")
    {
      t["type"] = a.Type;
      if (a.Type != "layered" && !t.contains("rect") && t.contains("image"))
      {
        const auto size = this->imageSize(t["image"].get<std::string>());
        t["rect"] = json::array({ 0, 0, size[0], size[1] }); // the whole image to begin with
      }
    }
    else if (a.Op == "image")
    {
      const auto size = this->imageSize(a.Image);
      t["image"] = a.Image;
      t["rect"] = json::array({ 0, 0, size[0], size[1] });
      for (const char* key : { "image_upper", "image_lower" })
      {
        for (const Point2& p : ReadPoints2(t.value(key, json())))
        {
          if (p[0] < 0 || p[1] < 0 || p[0] > size[0] || p[1] > size[1])
          {
            t.erase(key); // drawn on the old image: draw again
            break;
          }
        }
      }
    }
    else if (a.Op == "rect" || a.Op == "image_bound")
    {
      if (!t.contains("image") || !t["image"].is_string())
      {
        return Fail(error, QStringLiteral("region '%1' has no image").arg(Q(a.Region)));
      }
      const auto size = this->imageSize(t["image"].get<std::string>());
      const bool inside = a.Op == "rect"
        ? a.Rect[2] <= size[0] && a.Rect[3] <= size[1]
        : std::all_of(a.ImagePoints.begin(), a.ImagePoints.end(), [&size](const Point2& p) {
            return p[0] >= 0 && p[1] >= 0 && p[0] <= size[0] && p[1] <= size[1];
          });
      if (!inside)
      {
        return Fail(error, QStringLiteral("%1 lies outside the image (%2 x %3)")
                             .arg(QString::fromStdString(a.Op))
                             .arg(size[0])
                             .arg(size[1]));
      }
      if (a.Op == "rect")
      {
        t["rect"] = json::array({ a.Rect[0], a.Rect[1], a.Rect[2], a.Rect[3] });
      }
      else
      {
        t[a.Bound == "upper" ? "image_upper" : "image_lower"] = Points2(a.ImagePoints);
      }
    }
    else if (a.Op == "bound_surface")
    {
      if (!this->regionTexture(a.Surface, error))
      {
        return false;
      }
      t[a.Bound] = json{ { "surface", a.Surface } };
    }
    else if (a.Op == "bound_polyline")
    {
      json line = json::array();
      for (const Vec3& p : a.Polyline)
      {
        line.push_back(Point3(p));
      }
      t[a.Bound] = json{ { "polyline", line } };
    }
    else if (a.Op == "arrow")
    {
      if (!t.contains("arrows") || !t["arrows"].is_array())
      {
        t["arrows"] = json::array();
      }
      t["arrows"].push_back({ { "at", Point3(a.Arrow.At) }, { "direction", Point3(a.Arrow.Direction) } });
    }
  }
  catch (const std::exception& e)
  {
    return Fail(error, ErrorText(e));
  }
  return true;
}

/// Validates the edited document and prepares it (off the GUI thread unless replaying); an
/// open cut is synthesized again from the new model. False (and `error`) when it is not a
/// valid model, known at once only when synchronous.
bool IllustrationWorkflow::revalidate(QString* error)
{
  if (!this->Dirty)
  {
    return this->Problem.isEmpty() || Fail(error, this->Problem);
  }
  this->Dirty = false;
  this->Revalidation.stop();
  auto bundle = std::make_shared<IllustrationBundle>();
  const bool sync = this->synchronous() && !this->Worker.joinable();
  this->Problem.clear();
  this->prepare(bundle, FormatIllustrationModel(this->Document), [this]() {
    this->Problem.clear();
    const bool open = this->Cut != nullptr;
    const Stroke stroke = this->CutStroke;
    this->showModel();
    if (open)
    {
      this->cut(stroke, nullptr, false); // the same cut of the new model
    }
    this->status(QStringLiteral("The model is valid and prepared (%1 s)")
                   .arg(this->Bundle->PrepareSeconds, 0, 'f', 1));
  });
  if (sync && !this->Problem.isEmpty())
  {
    return Fail(error, this->Problem);
  }
  return true;
}

bool IllustrationWorkflow::saveModel(const QString& path, QString* error)
{
  if (this->Dirty)
  {
    this->revalidate(nullptr);
  }
  this->waitIdle(600000);
  if (!this->Problem.isEmpty())
  {
    return this->fail(QStringLiteral("Cannot save an incomplete model: %1").arg(this->Problem), error);
  }
  if (!this->ModelPath.isEmpty() && QFileInfo::exists(path) &&
      SameFile(path.toStdString(), this->ModelPath.toStdString()))
  {
    if (!this->Host || this->Host->batchMode() || this->Replaying)
    {
      return this->fail(
        QStringLiteral("%1: would overwrite the model that was read; save under another name")
          .arg(path),
        error);
    }
    if (QMessageBox::question(this->Host->dialogParent(), QStringLiteral("Save model"),
                              QStringLiteral("Overwrite the model %1 that was read?").arg(path)) !=
        QMessageBox::Yes)
    {
      return Fail(error, QStringLiteral("not saved"));
    }
  }
  try
  {
    WriteIllustrationModel(this->Document, this->BaseFolder, path.toStdString());
  }
  catch (const std::exception& e)
  {
    return this->fail(ErrorText(e), error);
  }
  this->ModelChanged = false;
  this->status(QStringLiteral("Saved the model to %1").arg(path));
  return true;
}

void IllustrationWorkflow::showReferenceCube()
{
  const int region = this->Bundle ? this->Bundle->Model.FindRegion(this->Selected.toStdString()) : -1;
  if (region < 0)
  {
    this->status(QStringLiteral("Select a region first (click it on the section)"));
    return;
  }
  auto bundle = this->Bundle;
  auto picture = std::make_shared<SynthesisImage>();
  auto problem = std::make_shared<std::string>();
  this->status(QStringLiteral("Synthesizing the reference cube of %1...").arg(this->Selected));
  this->runInBackground(
    [bundle, region, picture, problem]() {
      try
      {
        const ReferenceCube cube = MakeReferenceCube(*bundle->Fine, static_cast<std::size_t>(region), 64);
        *picture = DrawReferenceCube(cube, bundle->Model.Regions[static_cast<std::size_t>(region)].Texture);
      }
      catch (const std::exception& e)
      {
        *problem = OneLine(e.what());
      }
    },
    [this, picture, problem]() {
      if (!problem->empty())
      {
        this->status(QString::fromStdString(*problem));
        return;
      }
      QImage image(picture->Width, picture->Height, QImage::Format_RGB888);
      for (int y = 0; y < picture->Height; ++y)
      {
        for (int x = 0; x < picture->Width; ++x)
        {
          const float* p = picture->Pixel(x, y);
          auto c = [&](int k) { return std::clamp(static_cast<int>(std::lround(p[k])), 0, 255); };
          image.setPixel(x, y, qRgb(c(0), c(1), c(2)));
        }
      }
      if (this->Panel)
      {
        this->Panel->showCube(image);
      }
      this->status(QStringLiteral("The reference cube of %1").arg(this->Selected));
    });
}

}
