// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The Illustration workflow (pvgIllustrationWorkflow.h): the mode, the model, background work,
// the command line, scripts and the session.
#include "pvgIllustrationWorkflow.h"

#include "pvgAtomicFile.h"
#include "pvgDataLocator.h"
#include "pvgError.h"
#include "pvgIllustrationPanel.h"
#include "pvgJsonValue.h"
#include "pvgQVTKOpenGLWidget.h"
#include "pvgStudioKit.h"
#include "pvgStudioRegistry.h"
#include "pvgStudioScene.h"
#include "vtkPVGStroke.h"

#include <QApplication>
#include <QComboBox>
#include <QFile>
#include <QFileInfo>
#include <QVariant>
#include <QJsonObject>
#include <QMessageBox>
#include <QPushButton>

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkProperty.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderWindow.h>

#include <chrono>
#include <filesystem>
#include <iostream>

namespace pvg
{
namespace
{
double Seconds(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
}

IllustrationWorkflow::IllustrationWorkflow()
{
  vtkNew<vtkCallbackCommand> onStroke;
  onStroke->SetCallback(&IllustrationWorkflow::OnStroke);
  onStroke->SetClientData(this);
  this->Style->AddObserver(vtkPVGInteractorStyleStroke::StrokeCompletedEvent, onStroke);
  vtkNew<vtkCallbackCommand> onInteraction;
  onInteraction->SetCallback(&IllustrationWorkflow::OnInteraction);
  onInteraction->SetClientData(this);
  this->Style->AddObserver(vtkCommand::StartInteractionEvent, onInteraction);
  this->Style->AddObserver(vtkCommand::EndInteractionEvent, onInteraction);
  this->Style->OnModel = [this](int x, int y) {
    Vec3 p;
    return this->pickSurface(x, y, &p);
  };
  this->Main->SetBackground(0.86, 0.87, 0.90);
  this->Main->SetBackground2(0.62, 0.66, 0.74);
  this->Main->GradientBackgroundOn();
  this->Picker->SetTolerance(0.0005);
  this->Picker->PickFromListOn();
  this->OpenTimer.setInterval(16);
  QObject::connect(&this->OpenTimer, &QTimer::timeout, &this->Receiver,
                   [this]() { this->stepOpening(); });
  this->Turn = std::make_unique<CameraTurn>([this]() { this->render(); });
  this->Revalidation.setSingleShot(true);
  this->Revalidation.setInterval(300);
  QObject::connect(&this->Revalidation, &QTimer::timeout, &this->Receiver,
                   [this]() { this->revalidate(nullptr); });
}

IllustrationWorkflow::~IllustrationWorkflow()
{
  this->Queue.clear();
  if (this->Worker.joinable())
  {
    this->Worker.join(); // its result, queued to Receiver, is dropped with it
  }
  this->Style->RemoveAllObservers();
}

void IllustrationWorkflow::render()
{
  if (this->Host)
  {
    this->Main->ResetCameraClippingRange();
    this->Host->requestRender();
  }
}

void IllustrationWorkflow::status(const QString& message)
{
  if (this->Host)
  {
    this->Host->showStatus(message);
  }
  if (this->Panel)
  {
    this->Panel->showMessage(message);
  }
}

bool IllustrationWorkflow::fail(const QString& message, QString* error)
{
  if (error)
  {
    *error = message;
  }
  this->status(message);
  this->render();
  return false;
}

bool IllustrationWorkflow::synchronous() const
{
  return this->Replaying || (this->Host && this->Host->batchMode()) || !this->Host;
}

/// Runs `work` on the worker thread and `done` on the GUI thread after it; one job at a time,
/// in order. While a script replays (or in batch mode) both run at once, here.
void IllustrationWorkflow::runInBackground(std::function<void()> work, std::function<void()> done)
{
  if (this->synchronous() && !this->Worker.joinable())
  {
    work();
    done();
    return;
  }
  auto start = [this, work, done]() {
    this->Worker = std::thread([this, work, done]() {
      work();
      QMetaObject::invokeMethod(
        &this->Receiver,
        [this, done]() {
          this->Worker.join();
          done();
          if (!this->Queue.empty() && !this->Worker.joinable())
          {
            auto next = this->Queue.front();
            this->Queue.erase(this->Queue.begin());
            next();
          }
        },
        Qt::QueuedConnection);
    });
  };
  if (this->Worker.joinable())
  {
    this->Queue.push_back(start);
    return;
  }
  start();
}

bool IllustrationWorkflow::waitIdle(int ms)
{
  QElapsedTimer clock;
  clock.start();
  while ((this->Worker.joinable() || !this->Queue.empty() || this->OpenTimer.isActive()) &&
         clock.elapsed() < ms)
  {
    QApplication::processEvents(QEventLoop::AllEvents, 20);
  }
  return !this->Worker.joinable() && this->Queue.empty() && !this->OpenTimer.isActive();
}

/// Prepares a read model (both pyramid set-ups) off the GUI thread; `done` runs after, on it.
void IllustrationWorkflow::prepare(std::shared_ptr<IllustrationBundle> bundle,
                                   const std::string& text, std::function<void()> done)
{
  this->Preparing = true;
  this->updatePanel();
  const unsigned generation = ++this->PrepareGeneration; // a later model or edit wins
  auto problem = std::make_shared<std::string>();
  this->runInBackground(
    [bundle, problem, text, base = this->BaseFolder,
     coarse = !(this->Host && this->Host->batchMode())]() {
      try
      {
        if (!text.empty())
        {
          bundle->Model = ParseIllustrationModel(text, "the edited model", base);
        }
        const auto start = std::chrono::steady_clock::now();
        if (coarse) // a batch run shows only its last frame: no preview
        {
          IllustrationOptions options;
          options.Coarse = true;
          bundle->Coarse = std::make_unique<PreparedIllustration>(bundle->Model, options);
        }
        bundle->Fine = std::make_unique<PreparedIllustration>(bundle->Model, IllustrationOptions());
        bundle->PrepareSeconds = Seconds(start);
      }
      catch (const std::exception& e)
      {
        *problem = OneLine(e.what());
      }
    },
    [this, bundle, problem, done, generation]() {
      if (generation != this->PrepareGeneration)
      {
        return;
      }
      this->Preparing = false;
      if (!problem->empty())
      {
        this->Problem = QString::fromStdString(*problem);
        this->status(this->Problem);
        this->updatePanel();
        return;
      }
      this->Bundle = bundle;
      done();
      this->updatePanel();
    });
}

bool IllustrationWorkflow::openModel(const QString& path, QString* error)
{
  auto bundle = std::make_shared<IllustrationBundle>();
  try
  {
    const auto start = std::chrono::steady_clock::now();
    bundle->Model = ReadIllustrationModel(path.toStdString());
    (void)Seconds(start);
  }
  catch (const std::exception& e)
  {
    return this->fail(ErrorText(e), error);
  }
  this->Queue.clear();
  this->close();
  this->ModelPath = path;
  this->BaseFolder = QFileInfo(path).absolutePath().toStdString();
  this->Document = IllustrationModelToJson(bundle->Model);
  this->Problem.clear();
  this->ModelChanged = false;
  this->Selected.clear();
  this->Record = IllustrationScript{};
  this->SavedActions = 0;
  this->Bundle.reset();
  this->CameraPlaced = false; // the new model is fitted into the view
  this->status(QStringLiteral("Preparing %1 (%2 regions)...")
                 .arg(QFileInfo(path).fileName())
                 .arg(bundle->Model.Regions.size()));
  this->prepare(bundle, std::string(), [this, path]() {
    this->showModel();
    this->status(QStringLiteral("%1: %2 regions, %3 kB on disk, prepared in %4 s: draw a stroke "
                                "across it to cut")
                   .arg(QFileInfo(path).fileName())
                   .arg(this->Bundle->Model.Regions.size())
                   .arg(this->Bundle->Model.BytesOnDisk / 1024)
                   .arg(this->Bundle->PrepareSeconds, 0, 'f', 1));
  });
  return true;
}

const IllustrationSection* IllustrationWorkflow::section() const
{
  if (this->Fine)
  {
    return this->Fine.get();
  }
  return this->Cut ? &this->Cut->Section : nullptr;
}

const IllustrationModel* IllustrationWorkflow::model() const
{
  return this->Bundle ? &this->Bundle->Model : nullptr;
}

bool IllustrationWorkflow::hasUnsavedResults() const
{
  return this->ModelChanged;
}

QWidget* IllustrationWorkflow::createPanel(QWidget* parent)
{
  auto* panel = new IllustrationPanel(parent);
  // The tests reach the workflow through its panel (the window keeps its workflows private).
  panel->setProperty("pvgIllustrationWorkflow", QVariant::fromValue(static_cast<void*>(this)));
  this->Panel = panel;
  this->connectPanel(panel);
  this->updatePanel();
  return panel;
}

void IllustrationWorkflow::activate(StudioHost& host)
{
  this->Host = &host;
  vtkRenderWindow* window = host.view()->renderWindow();
  window->RemoveRenderer(host.scene().renderer());
  window->AddRenderer(this->Main);
  this->Style->ClearStroke();
  if (!this->Bundle && this->ModelPath.isEmpty())
  {
    // The shipped egg as the start data (Data/Illustration/egg.json).
    const QString egg =
      QString::fromStdString(ProjectDataDirectory() + "/Illustration/egg.json");
    if (QFileInfo::exists(egg) && !host.batchMode())
    {
      // After the command line's own --model, if any (runArguments runs before the loop).
      QTimer::singleShot(0, &this->Receiver, [this, egg]() {
        if (this->ModelPath.isEmpty() && this->Host)
        {
          this->openModel(egg, nullptr);
        }
      });
    }
  }
  this->render();
}

void IllustrationWorkflow::deactivate(StudioHost& host)
{
  this->OpenTimer.stop();
  this->Turn->finish();
  this->Style->ClearStroke();
  vtkRenderWindow* window = host.view()->renderWindow();
  window->RemoveRenderer(this->Main);
  window->AddRenderer(host.scene().renderer());
  this->Host = nullptr;
}

bool IllustrationWorkflow::runArguments(StudioHost& host, const WorkflowArguments& arguments,
                                        QString* error)
{
  auto last = [&arguments](const char* option) {
    const auto found = arguments.find(QString::fromLatin1(option));
    return found == arguments.end() ? QString() : found->second.last();
  };
  // A bad script is refused before any model is read and prepared.
  const QString script = last("--illustration-script");
  if (!script.isEmpty())
  {
    try
    {
      ReadIllustrationScript(script.toStdString());
    }
    catch (const std::exception& e)
    {
      return this->fail(ErrorText(e), error);
    }
  }
  QString model = last("--model");
  if (model.isEmpty() && host.batchMode() && this->ModelPath.isEmpty())
  {
    model = QString::fromStdString(ProjectDataDirectory() + "/Illustration/egg.json");
  }
  if (!model.isEmpty())
  {
    if (!this->openModel(model, error)) // prepared at once in batch mode, else in the background
    {
      return false;
    }
  }
  if (!script.isEmpty() && !this->replayScript(script, error))
  {
    return false;
  }
  const QString section = last("--section");
  if (!section.isEmpty() && !this->writeSection(section, error))
  {
    return false;
  }
  const QString save = last("--save-illustration-script");
  if (save.isEmpty())
  {
    return true;
  }
  if (host.batchMode())
  {
    return this->saveScript(save, error);
  }
  QObject::connect(qApp, &QCoreApplication::aboutToQuit, &this->Receiver, [this, save]() {
    QString why;
    if (!this->saveScript(save, &why))
    {
      std::cerr << "pvg-studio: " << why.toStdString() << std::endl;
    }
  });
  return true;
}

bool IllustrationWorkflow::replayScript(const QString& path, QString* error)
{
  IllustrationScript script;
  try
  {
    script = ReadIllustrationScript(path.toStdString());
  }
  catch (const std::exception& e)
  {
    return this->fail(ErrorText(e), error);
  }
  if (!this->waitIdle(600000))
  {
    return this->fail(QStringLiteral("%1: the model is still being prepared").arg(path), error);
  }
  this->Replaying = true;
  bool ok = true;
  for (std::size_t i = 0; i < script.Actions.size() && ok; ++i)
  {
    QString why;
    ok = this->apply(script.Actions[i], &why);
    if (!ok)
    {
      this->fail(QStringLiteral("%1: action %2 (%3): %4")
                   .arg(path)
                   .arg(i + 1)
                   .arg(QString::fromStdString(script.Actions[i].Op), why),
                 error);
    }
  }
  if (ok && !this->revalidate(error))
  {
    ok = false; // the edits at the end of the script leave an invalid model behind
  }
  this->Replaying = false;
  if (ok)
  {
    this->SavedActions = this->Record.Actions.size();
    this->status(QStringLiteral("Replayed %1 actions of %2").arg(script.Actions.size()).arg(path));
  }
  return ok;
}

bool IllustrationWorkflow::saveScript(const QString& path, QString* error)
{
  try
  {
    WriteTextFile(path.toStdString(), FormatIllustrationScript(this->Record));
  }
  catch (const std::exception& e)
  {
    return this->fail(ErrorText(e), error);
  }
  this->SavedActions = this->Record.Actions.size();
  this->status(QStringLiteral("Saved %1 actions to %2").arg(this->Record.Actions.size()).arg(path));
  return true;
}

QJsonObject IllustrationWorkflow::sessionState() const
{
  if (this->Record.Actions.empty() || this->ModelPath.isEmpty())
  {
    return {};
  }
  QJsonObject state;
  state.insert(QStringLiteral("model"), this->ModelPath);
  state.insert(QStringLiteral("script"),
               QString::fromStdString(FormatIllustrationScript(this->Record)));
  return state;
}

bool IllustrationWorkflow::restoreSession(StudioHost&, const QJsonObject& state, QString* error)
{
  IllustrationScript script;
  try
  {
    script = ParseIllustrationScript(state.value(QStringLiteral("script")).toString().toStdString(),
                                     "the session's illustration script");
  }
  catch (const std::exception& e)
  {
    return this->fail(ErrorText(e), error);
  }
  this->Replaying = true;
  bool ok = this->openModel(state.value(QStringLiteral("model")).toString(), error);
  for (std::size_t i = 0; ok && i < script.Actions.size(); ++i)
  {
    if (script.Actions[i].Op != "save") // what was saved stays saved; the rest is redone
    {
      ok = this->apply(script.Actions[i], error);
    }
  }
  this->Replaying = false;
  return ok;
}

bool IllustrationWorkflow::writeSection(const QString& path, QString* error)
{
  if (!this->waitIdle(600000) || !this->section())
  {
    return this->fail(QStringLiteral("--section: no section is shown (cut with --illustration-script first)"),
                      error);
  }
  try
  {
    const IllustrationSection& s = *this->section();
    QImage image(s.Width, s.Height, QImage::Format_RGBA8888);
    for (int y = 0; y < s.Height; ++y)
    {
      for (int x = 0; x < s.Width; ++x)
      {
        // Rows bottom-up in the section (y along the stroke, upwards), top first in a QImage.
        const std::size_t i = static_cast<std::size_t>(y) * s.Width + x;
        auto byte = [](float v) { return std::clamp(static_cast<int>(std::lround(v)), 0, 255); };
        image.setPixel(x, s.Height - 1 - y,
                       qRgba(byte(s.Colour.Values[3 * i]), byte(s.Colour.Values[3 * i + 1]),
                             byte(s.Colour.Values[3 * i + 2]), s.SourceX[i] >= 0 ? 255 : 0));
      }
    }
    AtomicFile file(path.toStdString());
    if (!image.save(QString::fromStdString(file.TemporaryPath()), "PNG"))
    {
      throw Error(path.toStdString() + ": cannot write the PNG image");
    }
    file.Commit();
  }
  catch (const std::exception& e)
  {
    return this->fail(ErrorText(e), error);
  }
  return true;
}

void IllustrationWorkflow::setStrokeMode(IllustrationStrokeMode mode)
{
  this->StrokeMode = mode;
  if (this->Panel)
  {
    this->Panel->StrokeMode->setCurrentIndex(static_cast<int>(mode));
  }
}

namespace
{
void CheckJsonName(const QString& option, const QString& value)
{
  if (!value.endsWith(QStringLiteral(".json"), Qt::CaseInsensitive))
  {
    throw InputError(option.toStdString() + ": '" + value.toStdString() + "' must name a .json file");
  }
}

const StudioWorkflowRegistration Registration({
  QStringLiteral("illustration"),
  QStringLiteral("Illustration"),
  QStringLiteral("cut a volumetric illustration model and design its inside (chapter 4; the "
                 "shipped egg unless --model)"),
  50,
  StudioStartData::Nothing,
  false,
  false,
  { { QStringLiteral("--model"), QStringLiteral("MODEL.json"),
      QStringLiteral("open an illustration model (pvg illustrate's JSON)"), false,
      [](const QString& value) { CheckJsonName(QStringLiteral("--model"), value); } },
    { QStringLiteral("--illustration-script"), QStringLiteral("FILE"),
      QStringLiteral("replay an illustration script (cuts and modeling) as if done by hand"),
      false, [](const QString& value) { CheckJsonName(QStringLiteral("--illustration-script"), value); } },
    { QStringLiteral("--save-illustration-script"), QStringLiteral("OUT"),
      QStringLiteral("write the illustration actions recorded to OUT (JSON) when the studio\n"
                     "quits (after the screenshot with --screenshot)"),
      false, [](const QString& value) { CheckJsonName(QStringLiteral("--save-illustration-script"), value); } },
    { QStringLiteral("--section"), QStringLiteral("OUT.png"),
      QStringLiteral("after --illustration-script, write the section shown (fine level) as RGBA PNG,\n"
                     "as pvg illustrate --section does"),
      false,
      [](const QString& value) {
        if (!value.endsWith(QStringLiteral(".png"), Qt::CaseInsensitive))
        {
          throw InputError("--section: '" + value.toStdString() + "' must name a .png file");
        }
      } } },
  {},
  []() { return std::make_unique<IllustrationWorkflow>(); },
  // `pvg-studio egg.json`: a JSON file that says it is a pvg-illustration model.
  [](const QString& file) {
    if (!file.endsWith(QStringLiteral(".json"), Qt::CaseInsensitive))
    {
      return false;
    }
    QFile in(file);
    return in.open(QIODevice::ReadOnly) && in.read(4096).contains("\"pvg-illustration\"");
  },
  QStringLiteral("--model"),
});
}
}
