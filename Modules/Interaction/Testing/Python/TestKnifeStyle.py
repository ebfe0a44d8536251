# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""vtkPVGInteractorStyleKnife from Python, from its module PVG::Interaction.

The style is in the PVGInteraction extension module (not PVGKnife any more) and in the `pvg`
package. Driven through vtkInteractorEventRecorder (no display is needed: the interactor is
never initialised), it records a left click and a drag as a knife script: one press, the
moves, one release, at the event times given, at the positions sent, with the renderer's
camera; ClearScript forgets them.
"""
import json
import unittest

from vtkmodules.vtkCommonCore import vtkCommand

from vtkmodules.vtkRenderingCore import (vtkInteractorEventRecorder, vtkRenderWindow,
                                         vtkRenderWindowInteractor, vtkRenderer)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL implementation)

import pvg
from pvg import PVGInteraction, PVGKnife


class KnifeStyleTest(unittest.TestCase):
    def test_module(self):
        self.assertTrue(hasattr(PVGInteraction, "vtkPVGInteractorStyleKnife"))
        self.assertFalse(hasattr(PVGKnife, "vtkPVGInteractorStyleKnife"))
        self.assertIs(pvg.vtkPVGInteractorStyleKnife, PVGInteraction.vtkPVGInteractorStyleKnife)

    def test_records_a_drag(self):
        renderer = vtkRenderer()
        renderer.GetActiveCamera().SetPosition(0, 0, 10)
        window = vtkRenderWindow()
        window.SetSize(320, 240)
        window.AddRenderer(renderer)
        interactor = vtkRenderWindowInteractor()
        interactor.SetRenderWindow(window)
        style = PVGInteraction.vtkPVGInteractorStyleKnife()
        interactor.SetInteractorStyle(style)
        seen = []
        # RecordedEvent (a constexpr member, not wrapped) is vtkCommand.UserEvent + 712.
        style.AddObserver(vtkCommand.UserEvent + 712,
                          lambda *args: seen.append(style.GetNumberOfEvents()))
        points = [(100, 120), (104, 120), (108, 121), (112, 121)]
        log = ["# StreamVersion 1.1", "LeftButtonPressEvent %d %d 0 0 0 0 0" % points[0]]
        log += ["MouseMoveEvent %d %d 0 0 0 0 0" % p for p in points[1:]]
        log.append("LeftButtonReleaseEvent %d %d 0 0 0 0 0" % points[-1])
        style.SetEventTime(0.25)
        recorder = vtkInteractorEventRecorder()
        recorder.SetInteractor(interactor)
        recorder.ReadFromInputStringOn()
        recorder.SetInputString("\n".join(log) + "\n")
        recorder.Play()
        self.assertEqual(style.GetNumberOfEvents(), 5)
        self.assertEqual(seen, [1, 2, 3, 4, 5])
        script = json.loads(style.GetScriptText())
        events = script["events"]
        self.assertEqual([e["type"] for e in events], ["press", "move", "move", "move", "release"])
        self.assertEqual(events[0]["button"], "left")
        self.assertEqual([(e["x"], e["y"]) for e in events],
                         [points[0]] + points[1:] + [points[-1]])
        self.assertTrue(all(e["t"] == 0.25 for e in events))
        self.assertEqual(script["camera"]["window_size"], [320, 240])
        self.assertAlmostEqual(script["camera"]["position"][2], 10.0)
        style.ClearScript()
        self.assertEqual(style.GetScriptText(), "")


if __name__ == "__main__":
    unittest.main()
