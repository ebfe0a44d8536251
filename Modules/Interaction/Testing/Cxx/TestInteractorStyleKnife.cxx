// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkPVGInteractorStyleKnife (PVG::Interaction): the gestures of the sphere slice, synthesized
// as interactor events, are recorded as the same script (times, buttons, positions, camera); the view is
// turned as the replay turns it; the recording replays to the slice's result.
#include "pvgKnifeScript.h"
#include "pvgKnifeSession.h"
#include "pvgKnifeTestSupport.h"
#include "vtkPVGInteractorStyleKnife.h"

#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
using namespace pvg;

TEST(InteractorStyleKnife, RecordsWhatTheHandDidAndReplaysIt)
{
  // The slice's gestures on whole pixels (an interactor reports integer positions).
  KnifeScript script = test::SphereSliceScript();
  for (KnifeEvent& e : script.Events)
  {
    e.X = std::round(e.X);
    e.Y = std::round(e.Y);
  }
  vtkNew<vtkRenderer> renderer;
  ApplyCamera(script.Camera, renderer->GetActiveCamera());
  vtkNew<vtkRenderWindow> window;
  window->OffScreenRenderingOn();
  window->SetSize(script.Camera.WindowSize[0], script.Camera.WindowSize[1]);
  window->AddRenderer(renderer);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  vtkNew<vtkPVGInteractorStyleKnife> style;
  interactor->SetInteractorStyle(style);
  for (const KnifeEvent& e : script.Events)
  {
    interactor->SetEventInformation(static_cast<int>(e.X), static_cast<int>(e.Y), 0, 0);
    style->SetEventTime(e.T);
    const bool left = e.Button == KnifeButton::Left;
    const unsigned long id = e.Type == KnifeEventType::Move ? vtkCommand::MouseMoveEvent
      : e.Type == KnifeEventType::Press
      ? (left ? vtkCommand::LeftButtonPressEvent : vtkCommand::RightButtonPressEvent)
      : (left ? vtkCommand::LeftButtonReleaseEvent : vtkCommand::RightButtonReleaseEvent);
    interactor->InvokeEvent(id);
  }
  ASSERT_EQ(style->GetNumberOfEvents(), static_cast<int>(script.Events.size()));
  const KnifeScript recorded = ParseKnifeScript(style->GetScriptText(), "recorded");
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_NEAR(recorded.Camera.Position[k], script.Camera.Position[k], 1e-9);
  }
  EXPECT_EQ(recorded.Camera.WindowSize, script.Camera.WindowSize);
  for (std::size_t i = 0; i < script.Events.size(); ++i)
  {
    EXPECT_EQ(recorded.Events[i].Type, script.Events[i].Type) << i;
    EXPECT_EQ(recorded.Events[i].Button, script.Events[i].Button) << i;
    EXPECT_EQ(recorded.Events[i].X, script.Events[i].X) << i;
    EXPECT_EQ(recorded.Events[i].Y, script.Events[i].Y) << i;
    EXPECT_DOUBLE_EQ(recorded.Events[i].T, script.Events[i].T) << i;
  }
  // The right drag turned the view round to +x, as the replay turns it.
  const double* position = renderer->GetActiveCamera()->GetPosition();
  EXPECT_NEAR(position[0], 15.0, 1e-6);
  EXPECT_NEAR(position[2], 0.0, 1e-6);

  // Replayed, the recording cuts the sphere as the script does.
  const SolidMesh sphere = SolidMesh::FromIndexedMesh(test::ScenarioSphere(), "sphere");
  const KnifeOutcome fromScript = ReplayKnifeScript(sphere, script, "script");
  const KnifeOutcome fromRecording = ReplayKnifeScript(sphere, recorded, "recorded");
  ASSERT_EQ(fromRecording.Pieces.size(), fromScript.Pieces.size());
  for (std::size_t p = 0; p < fromScript.Pieces.size(); ++p)
  {
    EXPECT_EQ(fromRecording.Pieces[p].Kept, fromScript.Pieces[p].Kept);
    EXPECT_NEAR(fromRecording.Pieces[p].Volume, fromScript.Pieces[p].Volume,
                1e-9 * fromScript.Pieces[p].Volume);
  }
  style->ClearScript();
  EXPECT_EQ(style->GetScriptText(), "");
}
}
