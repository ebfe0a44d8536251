// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// pvg-studio: the Qt6 desktop shell of PVG. See Documentation/studio.md. The workflows and
// their options come from the registry (pvgStudioRegistry.h): nothing here names one.
#include "pvgAtomicFile.h"
#include "pvgDataLocator.h"
#include "pvgError.h"
#include "pvgQVTKOpenGLWidget.h"
#include "pvgStudioMainWindow.h"
#include "pvgStudioMeasure.h"
#include "pvgStudioScene.h"
#include "pvgStudioOptions.h"
#include "pvgStudioRegistry.h"
#include "pvgStudioScreenshot.h"
#include "pvgStudioSession.h"

#include <QApplication>
#include <QFile>
#include <QFileInfo>
#include <QJsonObject>
#include <QMessageBox>
#include <QPushButton>

#include "vtkPVGStroke.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkSmartPointer.h>

#include <iostream>
#include <memory>
#include <string>

namespace
{
int Fail(const std::string& message)
{
  std::cerr << "pvg-studio: " << pvg::OneLine(message) << std::endl;
  return 2;
}

// In --screenshot mode stderr carries one line for bad input; Qt's notes about the session
// ("XDG_RUNTIME_DIR not set", ...) would add lines. They stay visible with PVG_STUDIO_VERBOSE=1.
void QuietMessages(QtMsgType type, const QMessageLogContext&, const QString& message)
{
  if (type == QtCriticalMsg || type == QtFatalMsg)
  {
    std::cerr << "pvg-studio: " << message.toStdString() << std::endl;
  }
}
}

int main(int argc, char* argv[])
{
  pvg::StartStudioClock(); // --measure-responsiveness times the start-up from here
  const double beforeMain = pvg::MillisecondsSinceProcessStart();
  for (int i = 1; i < argc; ++i)
  {
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h")
    {
      std::cout << pvg::StudioUsage().toStdString(); // before QApplication: needs no display
      return 0;
    }
    const bool quiet = std::string(argv[i]).rfind("--screenshot", 0) == 0 ||
      std::string(argv[i]).rfind("--measure-responsiveness", 0) == 0;
    if (quiet && !qEnvironmentVariableIsSet("PVG_STUDIO_VERBOSE"))
    {
      qInstallMessageHandler(QuietMessages); // before QApplication, which emits most of them
    }
  }
  // Must precede QApplication: Qt creates every context from the default format.
  pvg::QVTKOpenGLWidget::setDefaultSurfaceFormat();
  QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("pvg-studio"));
  QApplication::setOrganizationName(QStringLiteral("PVG"));

  pvg::StudioOptions options;
  try
  {
    options = pvg::ParseStudioOptions(QApplication::arguments());
  }
  catch (const std::exception& e)
  {
    return Fail(e.what());
  }
  if (options.Help)
  {
    std::cout << pvg::StudioUsage().toStdString();
    return 0;
  }
  // --measure-responsiveness runs the interactive path (open after show) but asks nothing.
  const bool measure = !options.Measure.isEmpty();
  const bool screenshot = !options.Screenshot.isEmpty();
  const bool batch = screenshot || measure;
  if (batch)
  {
    // VTK's messages would add lines to the one line a batch run prints for bad input. The
    // output window is silenced rather than GlobalWarningDisplay, which would also stop the
    // ErrorEvent that the workflows observe on their filters.
    vtkOutputWindow::GetInstance()->SetDisplayModeToNever();
  }
  vtkSmartPointer<vtkPVGStroke> measureStroke;
  if (measure)
  {
    // The --stroke given is replayed as mouse events, not run as a stroke file.
    const auto strokes = options.Arguments.find(QStringLiteral("--stroke"));
    if (strokes != options.Arguments.end())
    {
      measureStroke = vtkSmartPointer<vtkPVGStroke>::New();
      // An observer takes the error from VTK's log: the one line below says it.
      measureStroke->AddObserver(vtkCommand::ErrorEvent, vtkNew<vtkCallbackCommand>());
      if (!measureStroke->Load(strokes->second.first().toUtf8().constData()))
      {
        return Fail(measureStroke->GetErrorMessage());
      }
      options.Arguments.erase(strokes);
    }
    try
    {
      pvg::AtomicFile probe(options.Measure.toStdString()); // the folder, before any work
    }
    catch (const std::exception& e)
    {
      return Fail(e.what());
    }
  }

  // The autosave of a studio that did not quit cleanly (pvgStudioSession.h): restored with
  // --restore, offered otherwise (never in --screenshot mode, which asks nothing).
  QJsonObject session;
  QString orphan;
  const QStringList orphans = measure ? QStringList() : pvg::OrphanStudioSessions();
  if (options.Restore && orphans.isEmpty())
  {
    return Fail("--restore: no session to restore in " + pvg::StudioSessionFolder().toStdString());
  }
  if (!orphans.isEmpty() && (options.Restore || !batch))
  {
    orphan = orphans.first();
    try
    {
      session = pvg::ReadStudioSession(orphan);
    }
    catch (const std::exception& e)
    {
      if (options.Restore)
      {
        return Fail(e.what());
      }
      std::cerr << "pvg-studio: ignoring " << pvg::OneLine(e.what()) << std::endl;
      orphan.clear();
    }
  }
  if (!session.isEmpty() && !options.Restore)
  {
    const QString data = QFileInfo(session.value(QStringLiteral("file")).toString()).fileName();
    QMessageBox ask(
      QMessageBox::Question, QStringLiteral("PVG Studio"),
      QStringLiteral("PVG Studio did not quit cleanly last time. Restore its session (%1, %2)?")
        .arg(data.isEmpty() ? QStringLiteral("no file") : data,
             QStringList(session.value(QStringLiteral("workflows")).toObject().keys()).join(", ")));
    QPushButton* restore = ask.addButton(QStringLiteral("Restore"), QMessageBox::AcceptRole);
    QPushButton* discard = ask.addButton(QStringLiteral("Discard"), QMessageBox::DestructiveRole);
    ask.addButton(QStringLiteral("Not now"), QMessageBox::RejectRole); // keeps the file
    ask.setDefaultButton(restore);
    ask.exec();
    if (ask.clickedButton() != restore)
    {
      if (ask.clickedButton() == discard)
      {
        QFile::remove(orphan);
      }
      session = QJsonObject();
    }
  }
  if (!session.isEmpty())
  {
    if (!options.File.isEmpty())
    {
      // The person chose to restore: the session's data, not the FILE given.
      std::cerr << "pvg-studio: restoring the session's file instead of "
                << options.File.toStdString() << std::endl;
    }
    options.File = session.value(QStringLiteral("file")).toString();
    if (options.Preset.isEmpty())
    {
      options.Preset = session.value(QStringLiteral("preset")).toString();
    }
  }

  const pvg::StudioWorkflowInfo* chosen = pvg::FindStudioWorkflow(options.Workflow);
  const pvg::StudioStartData start = chosen ? chosen->StartData : pvg::StudioStartData::DefaultHead;
  QString file = options.File;
  if (file.isEmpty() && start != pvg::StudioStartData::Nothing)
  {
    file = QString::fromStdString(pvg::DefaultHeadVolume());
    if (file.isEmpty() && batch && start == pvg::StudioStartData::DefaultHead)
    {
      return Fail("no FILE given and the default head KmeansTest_T1UCharRaw.nii.gz was not found "
                  "(install insighttoolkit5-examples or set PVG_DATA_PATH)");
    }
  }

  pvg::StudioMainWindow window;
  window.setBatchMode(batch);
  window.setFullQualityFrames(screenshot); // a picture is taken of its first frame
  window.resize(options.Size);
  if (chosen)
  {
    window.activateWorkflow(chosen->Id);
  }
  std::unique_ptr<pvg::ResponsivenessProbe> probe;
  if (measure)
  {
    probe = std::make_unique<pvg::ResponsivenessProbe>(window, options.Measure, measureStroke);
    probe->mark(QStringLiteral("before_main"), beforeMain);
    probe->mark(QStringLiteral("qt_and_window"), pvg::StudioClock().nsecsElapsed() / 1e6);
  }
  if (screenshot)
  {
    // Check the output folder before any rendering.
    try
    {
      pvg::AtomicFile probe(options.Screenshot.toStdString());
    }
    catch (const std::exception& e)
    {
      return Fail(e.what());
    }
    if (!file.isEmpty() && !window.openFile(file))
    {
      return Fail(window.errorMessage().toStdString());
    }
    if (!options.Preset.isEmpty() && !window.setPreset(options.Preset))
    {
      return Fail(window.errorMessage().toStdString());
    }
  }

  if (!screenshot && !file.isEmpty())
  {
    // Opened before the window is shown, so that its first frame is the data's, not an empty
    // view (a frame costs hundreds of ms on llvmpipe); setView below places the camera for the
    // view's final size.
    if (!window.openFile(file) && measure)
    {
      return Fail(window.errorMessage().toStdString());
    }
    if (probe)
    {
      probe->mark(QStringLiteral("read"), window.scene().lastReadMilliseconds());
      probe->mark(QStringLiteral("volume_setup"), window.scene().lastSetupMilliseconds());
      probe->mark(QStringLiteral("opened"), pvg::StudioClock().nsecsElapsed() / 1e6);
    }
  }
  window.show(); // lays the window out: the view has its final size from here on
  if (probe)
  {
    probe->mark(QStringLiteral("shown"), pvg::StudioClock().nsecsElapsed() / 1e6);
  }
  if (!screenshot)
  {
    if (file.isEmpty() && start != pvg::StudioStartData::Nothing)
    {
      window.showStatus(QStringLiteral("The default head was not found: open a file"));
    }
    if (!options.Preset.isEmpty())
    {
      window.setPreset(options.Preset);
    }
  }
  window.setView(options.View);

  // The active workflow's own options (--stroke, --contours, --script, ...).
  QString error;
  if (!window.runWorkflowArguments(options.Arguments, &error))
  {
    if (batch)
    {
      return Fail(error.toStdString());
    }
    window.showStatus(error);
  }
  if (!session.isEmpty())
  {
    if (!window.restoreWorkflows(session, &error))
    {
      if (batch)
      {
        return Fail(error.toStdString());
      }
      window.showStatus(error);
    }
    if (!batch)
    {
      QFile::remove(orphan); // from here on this process autosaves what was restored
    }
  }
  if (!batch)
  {
    window.startAutosave();
  }

  std::unique_ptr<pvg::ScreenshotTaker> taker;
  if (screenshot)
  {
    taker = std::make_unique<pvg::ScreenshotTaker>(window, options.Screenshot);
  }
  return app.exec();
}
