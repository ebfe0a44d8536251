// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// A trivial workflow that exists only in the test build of the studio (pvg-studio-test): it
// shows that a workflow registers from its own source file, with its own option and panel,
// and opens with --workflow test-cube --screenshot, with no other file of the studio changed.
// Testing/E2E/test_studio_registry.py drives it.
#include "pvgError.h"
#include "pvgQVTKOpenGLWidget.h"
#include "pvgStudioRegistry.h"
#include "pvgStudioScene.h"
#include "pvgStudioWorkflow.h"
#include "pvgWorkflowPanel.h"

#include <QColor>
#include <QLabel>
#include <QVBoxLayout>

#include <vtkActor.h>
#include <vtkCubeSource.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

namespace pvg
{
namespace
{
/// Draws a cube of the --cube-colour in a renderer of its own (like the sketch canvas).
class TestCubeWorkflow : public StudioWorkflow
{
public:
  TestCubeWorkflow()
  {
    vtkNew<vtkCubeSource> cube;
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(cube->GetOutputPort());
    this->Cube->SetMapper(mapper);
    this->Cube->GetProperty()->LightingOff(); // one flat colour, easy to find in a screenshot
    this->Cube->RotateX(30.0);
    this->Cube->RotateY(40.0);
    this->Renderer->SetBackground(0.1, 0.1, 0.1);
    this->Renderer->AddActor(this->Cube);
    this->setColour(QStringLiteral("red"));
  }

  QWidget* createPanel(QWidget* parent) override
  {
    QVBoxLayout* layout = nullptr;
    QWidget* panel = CreateWorkflowPanel(parent, QStringLiteral("TestCubePanel"),
                                         QStringLiteral("A test workflow: one cube."), layout);
    layout->addWidget(new QLabel(QStringLiteral("Cube"), panel));
    layout->addStretch(1);
    return panel;
  }

  void activate(StudioHost& host) override
  {
    vtkRenderWindow* window = host.view()->renderWindow();
    window->RemoveRenderer(host.scene().renderer());
    window->AddRenderer(this->Renderer);
    this->Renderer->ResetCamera();
    host.showStatus(QStringLiteral("Test cube workflow"));
  }

  void deactivate(StudioHost& host) override
  {
    vtkRenderWindow* window = host.view()->renderWindow();
    window->RemoveRenderer(this->Renderer);
    window->AddRenderer(host.scene().renderer());
  }

  bool runArguments(StudioHost& host, const WorkflowArguments& arguments, QString*) override
  {
    const auto colour = arguments.find(QStringLiteral("--cube-colour"));
    if (colour != arguments.end())
    {
      this->setColour(colour->second.last());
      host.requestRender();
    }
    return true;
  }

private:
  void setColour(const QString& name)
  {
    const QColor colour = QColor::fromString(name);
    this->Cube->GetProperty()->SetColor(colour.redF(), colour.greenF(), colour.blueF());
  }

  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkActor> Cube;
};

const StudioWorkflowRegistration Registration({
  QStringLiteral("test-cube"),
  QStringLiteral("Test cube"),
  QStringLiteral("a test workflow that shows one cube"),
  1000,
  StudioStartData::Nothing,
  false,
  false,
  { { QStringLiteral("--cube-colour"), QStringLiteral("NAME"),
      QStringLiteral("the cube's colour, a Qt colour name (red)"), false,
      [](const QString& value) {
        if (!QColor::isValidColorName(value))
        {
          throw InputError("--cube-colour: '" + value.toStdString() + "' is not a colour name");
        }
      } } },
  {},
  []() { return std::make_unique<TestCubeWorkflow>(); },
});
}
}
