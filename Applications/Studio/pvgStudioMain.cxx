// pvg-studio: the Qt6 desktop shell of PVG. See Documentation/studio.md.
#include "pvgAtomicFile.h"
#include "pvgCatcherWorkflow.h"
#include "pvgDataLocator.h"
#include "pvgError.h"
#include "pvgQVTKOpenGLWidget.h"
#include "pvgSketchWorkflow.h"
#include "pvgStudioMainWindow.h"
#include "pvgStudioOptions.h"
#include "pvgTopologyWorkflow.h"

#include <QApplication>
#include <QImage>
#include <QPixmap>
#include <QTimer>

#include <vtkObject.h>

#include <cstdlib>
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

// Counts pixels of a region that differ clearly from a colour.
long CountDifferent(const QImage& image, const QRect& region, QRgb colour)
{
  long count = 0;
  const QRect r = region.intersected(image.rect());
  for (int y = r.top(); y <= r.bottom(); ++y)
  {
    for (int x = r.left(); x <= r.right(); ++x)
    {
      const QRgb p = image.pixel(x, y);
      if (std::abs(qRed(p) - qRed(colour)) + std::abs(qGreen(p) - qGreen(colour)) +
          std::abs(qBlue(p) - qBlue(colour)) > 24)
      {
        ++count;
      }
    }
  }
  return count;
}

/**
 * --screenshot: waits until the view has drawn a VTK frame at its final size, grabs the whole
 * window (QWidget::grab, which asks the QOpenGLWidget for its framebuffer), writes it to a
 * temporary name and renames it, then quits.
 */
class ScreenshotTaker : public QObject
{
public:
  ScreenshotTaker(pvg::StudioMainWindow& window, QString path)
    : Window(window)
    , Path(std::move(path))
  {
    QObject::connect(window.view(), &pvg::QVTKOpenGLWidget::frameRendered, this,
      [this](const QSize& size) { this->frameRendered(size); });
    // A frame should come within seconds even on llvmpipe; never hang a batch run.
    QTimer::singleShot(120000, this, [this]() {
      std::cerr << "pvg-studio: no frame was rendered within 120 s (no X server with GLX?)"
                << std::endl;
      QCoreApplication::exit(1);
    });
  }

private:
  void frameRendered(const QSize& size)
  {
    const qreal ratio = this->Window.view()->devicePixelRatioF();
    const QSize expected(qRound(this->Window.view()->width() * ratio),
      qRound(this->Window.view()->height() * ratio));
    if (this->Scheduled || size != expected)
    {
      return; // a frame of an earlier size: the layout is still settling
    }
    this->Scheduled = true;
    // Grab after paintGL has returned and Qt has composed the window.
    QTimer::singleShot(0, this, [this]() { QCoreApplication::exit(this->grabAndWrite()); });
  }

  int grabAndWrite()
  {
    const QImage image = this->Window.grab().toImage().convertToFormat(QImage::Format_RGB32);
    pvg::QVTKOpenGLWidget* view = this->Window.view();
    const QRect viewRect(view->mapTo(&this->Window, QPoint(0, 0)), view->size());
    const qreal ratio = image.width() / static_cast<qreal>(this->Window.width());
    const QRect viewPixels(qRound(viewRect.x() * ratio), qRound(viewRect.y() * ratio),
      qRound(viewRect.width() * ratio), qRound(viewRect.height() * ratio));
    // A view of nothing but background means the VTK frame did not reach the window.
    const QRgb background = image.pixel(viewPixels.left() + 2, viewPixels.top() + 2);
    if (CountDifferent(image, viewPixels, background) == 0)
    {
      std::cerr << "pvg-studio: warning: the view in the screenshot shows only background"
                << std::endl;
    }
    try
    {
      pvg::AtomicFile file(this->Path.toStdString());
      if (!image.save(QString::fromStdString(file.TemporaryPath()), "PNG"))
      {
        throw pvg::Error(this->Path.toStdString() + ": cannot write the PNG image");
      }
      file.Commit();
    }
    catch (const std::exception& e)
    {
      return Fail(e.what());
    }
    return 0;
  }

  pvg::StudioMainWindow& Window;
  QString Path;
  bool Scheduled = false;
};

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
  for (int i = 1; i < argc; ++i)
  {
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h")
    {
      std::cout << pvg::StudioUsage().toStdString(); // before QApplication: needs no display
      return 0;
    }
    const bool screenshot = std::string(argv[i]).rfind("--screenshot", 0) == 0;
    if (screenshot && !qEnvironmentVariableIsSet("PVG_STUDIO_VERBOSE"))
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
  const bool batch = !options.Screenshot.isEmpty();
  if (batch)
  {
    // VTK's own messages would add lines to the one line a batch run prints for bad input.
    vtkObject::GlobalWarningDisplayOff();
  }

  QString file = options.File;
  const bool sketching = options.Workflow == "sketch";
  if (file.isEmpty() && !sketching) // the sketch canvas is the model's own view: no volume
  {
    file = QString::fromStdString(pvg::DefaultHeadVolume());
    // The topology workflow draws on a volume but needs none to show a loaded stack.
    if (file.isEmpty() && batch && options.Workflow != "topology")
    {
      return Fail("no FILE given and the default head KmeansTest_T1UCharRaw.nii.gz was not found "
                  "(install insighttoolkit5-examples or set PVG_DATA_PATH)");
    }
  }

  pvg::StudioMainWindow window;
  window.setBatchMode(batch);
  window.resize(options.Size);
  auto catcherWorkflow = std::make_unique<pvg::CatcherWorkflow>();
  pvg::CatcherWorkflow* catcher = catcherWorkflow.get();
  window.addWorkflow(std::move(catcherWorkflow));
  auto topologyWorkflow = std::make_unique<pvg::TopologyWorkflow>();
  pvg::TopologyWorkflow* topology = topologyWorkflow.get();
  window.addWorkflow(std::move(topologyWorkflow));
  auto sketchWorkflow = std::make_unique<pvg::SketchWorkflow>();
  pvg::SketchWorkflow* sketch = sketchWorkflow.get();
  window.addWorkflow(std::move(sketchWorkflow));
  // Volumes open in the catcher, meshes in Inspect, unless --workflow (or the menu) chose.
  window.setVolumeWorkflow(pvg::CatcherWorkflow::workflowName());
  if (options.Workflow == "catcher")
  {
    window.activateWorkflow(pvg::CatcherWorkflow::workflowName());
  }
  else if (options.Workflow == "topology")
  {
    window.activateWorkflow(pvg::TopologyWorkflow::workflowName());
  }
  else if (sketching)
  {
    window.activateWorkflow(pvg::SketchWorkflow::workflowName());
  }
  else if (options.Workflow == "inspect")
  {
    window.activateWorkflow(QStringLiteral("Inspect"));
  }
  if (batch)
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

  window.show(); // lays the window out: the view has its final size from here on
  if (!batch)
  {
    if (!file.isEmpty())
    {
      window.openFile(file);
    }
    else if (!sketching)
    {
      window.showStatus(QStringLiteral("The default head was not found: open a file"));
    }
    if (!options.Preset.isEmpty())
    {
      window.setPreset(options.Preset);
    }
  }
  window.setView(options.View);

  // --stroke: each file runs through the catcher as a drawn stroke would (later ones add).
  for (const QString& stroke : options.Strokes)
  {
    QString error;
    if (!catcher->catchStrokeFile(stroke, false, &error))
    {
      if (batch)
      {
        return Fail(error.toStdString());
      }
      window.showStatus(error);
      break;
    }
  }

  // --contours: load, enumerate and show a candidate as the panel's buttons would.
  if (!options.Contours.isEmpty())
  {
    QString error;
    const bool ok = topology->loadContours(options.Contours, &error) &&
      topology->enumerate(&error) &&
      (options.Choose <= 0 || topology->choose(options.Choose, &error));
    if (!ok)
    {
      if (batch)
      {
        return Fail(error.toStdString());
      }
      window.showStatus(error);
    }
  }

  // --script: replayed through the sketch workflow's buttons and strokes, and recorded again.
  if (!options.Script.isEmpty())
  {
    QString error;
    if (!sketch->replayScript(options.Script, &error))
    {
      if (batch)
      {
        return Fail(error.toStdString());
      }
      window.showStatus(error);
    }
  }
  // --save-script: what was recorded, when the studio quits.
  if (!options.SaveScript.isEmpty())
  {
    if (batch)
    {
      QString error;
      if (!sketch->saveScript(options.SaveScript, &error))
      {
        return Fail(error.toStdString());
      }
    }
    else
    {
      QObject::connect(&app, &QCoreApplication::aboutToQuit, [sketch, &options]() {
        QString error;
        if (!sketch->saveScript(options.SaveScript, &error))
        {
          std::cerr << "pvg-studio: " << error.toStdString() << std::endl;
        }
      });
    }
  }

  std::unique_ptr<ScreenshotTaker> taker;
  if (batch)
  {
    taker = std::make_unique<ScreenshotTaker>(window, options.Screenshot);
  }
  return app.exec();
}
