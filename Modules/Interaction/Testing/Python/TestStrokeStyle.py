# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""vtkPVGInteractorStyleStroke and vtkPVGStrokeRepresentation from Python.

The event tests drive the style through vtkInteractorEventRecorder and need no display (the
interactor is never initialised, so nothing renders). The overlay test renders offscreen and
needs an X server with GLX (Debian's VTK): without DISPLAY it is skipped, and the script exits
125 (ctest: skipped) when every test was skipped.
"""
import math
import os
import sys
import unittest

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkRenderingCore import (vtkInteractorEventRecorder, vtkRenderWindow,
                                         vtkRenderWindowInteractor, vtkRenderer,
                                         vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL implementation)

import pvg

SIZE = 300


def drag_log(points, button="Left", modifiers=0):
    """A recorded drag (stream version 1.1) through display points."""
    lines = ["# StreamVersion 1.1"]
    x, y = points[0]
    lines.append(f"{button}ButtonPressEvent {x} {y} {modifiers} 0 0 0")
    for x, y in points[1:]:
        lines.append(f"MouseMoveEvent {x} {y} {modifiers} 0 0 0")
    lines.append(f"{button}ButtonReleaseEvent {x} {y} {modifiers} 0 0 0")
    return "\n".join(lines) + "\n"


def circle(radius=80, steps=71):
    """Clockwise on screen from the top, ends 5 degrees apart (closed)."""
    return [(round(150 + radius * math.cos(math.radians(90 - 5 * i))),
             round(150 + radius * math.sin(math.radians(90 - 5 * i)))) for i in range(steps)]


class Scene:
    def __init__(self, offscreen=False):
        self.renderer = vtkRenderer()
        self.renderer.SetBackground(0, 0, 0)
        self.window = vtkRenderWindow()
        self.window.SetSize(SIZE, SIZE)
        if offscreen:
            self.window.SetOffScreenRendering(1)
        self.window.AddRenderer(self.renderer)
        self.interactor = vtkRenderWindowInteractor()
        self.interactor.SetRenderWindow(self.window)
        self.style = pvg.vtkPVGInteractorStyleStroke()
        self.interactor.SetInteractorStyle(self.style)
        self.strokes = []
        self.style.AddObserver(pvg.vtkPVGInteractorStyleStroke.StrokeCompletedEvent,
                               self.on_stroke)

    def on_stroke(self, style, event):
        stroke = style.GetStroke()
        self.strokes.append((stroke.GetNumberOfPoints(), stroke.IsClosed(), style.GetSubtract()))

    def play(self, log):
        recorder = vtkInteractorEventRecorder()
        recorder.SetInteractor(self.interactor)
        recorder.ReadFromInputStringOn()
        recorder.SetInputString(log)
        recorder.Play()
        recorder.Off()


class StrokeStyleTest(unittest.TestCase):
    def test_event_id(self):
        self.assertEqual(pvg.vtkPVGInteractorStyleStroke.StrokeCompletedEvent,
                         vtkCommand.UserEvent + 1)

    def test_circle_drag_fires_one_closed_stroke(self):
        scene = Scene()
        scene.play(drag_log(circle()))
        self.assertEqual(scene.strokes, [(71, True, False)])
        stroke = scene.style.GetStroke()
        size = [0, 0]
        stroke.GetWindowSize(size)
        self.assertEqual(size, [SIZE, SIZE])
        self.assertTrue(stroke.IsClockwise())
        self.assertTrue(scene.style.GetRepresentation().IsHatched())
        self.assertTrue(scene.renderer.HasViewProp(scene.style.GetRepresentation()))

    def test_shift_drag_subtracts_and_click_fires_nothing(self):
        scene = Scene()
        scene.play(drag_log([(60 + 10 * i, 200) for i in range(10)], modifiers=1))
        self.assertEqual(scene.strokes, [(10, False, True)])
        scene.play(drag_log([(40, 40)]))
        self.assertEqual(len(scene.strokes), 1, "a click fires nothing")

    def test_right_drag_rotates(self):
        scene = Scene()
        scene.renderer.ResetCamera()
        before = scene.renderer.GetActiveCamera().GetPosition()
        scene.play(drag_log([(150 + 10 * i, 150) for i in range(8)], button="Right"))
        after = scene.renderer.GetActiveCamera().GetPosition()
        self.assertGreater(np.linalg.norm(np.subtract(after, before)), 1e-3)
        self.assertEqual(scene.strokes, [])

    @unittest.skipUnless(os.environ.get("DISPLAY"), "no DISPLAY: offscreen rendering needs GLX")
    def test_overlay_is_drawn_in_yellow(self):
        scene = Scene(offscreen=True)
        scene.window.Render()
        scene.play(drag_log(circle()))
        scene.window.Render()
        grab = vtkWindowToImageFilter()
        grab.SetInput(scene.window)
        grab.Update()
        pixels = vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars())
        pixels = pixels.reshape(SIZE, SIZE, -1)[..., :3].astype(int)  # rows from the bottom
        yellow = (pixels[..., 0] > 200) & (pixels[..., 1] > 170) & (pixels[..., 2] < 90)
        self.assertGreater(yellow.sum(), 300, "the stroke and its ticks are drawn")
        # On the circle's top (y = 230) and nothing far outside it.
        self.assertTrue(yellow[228:233, 140:160].any(), "the line passes the top of the circle")
        self.assertFalse(yellow[250:, :].any(), "nothing is drawn above the circle")
        # The ticks point inward: yellow just inside the circle's rightmost point, not outside.
        self.assertTrue(yellow[145:155, 218:227].any(), "ticks inside")
        self.assertFalse(yellow[145:155, 234:245].any(), "no ticks outside")
        scene.style.ClearStroke()
        self.assertEqual(scene.style.GetStroke().GetNumberOfPoints(), 0)


if __name__ == "__main__":
    result = unittest.main(exit=False).result
    if not result.wasSuccessful():
        sys.exit(1)
    sys.exit(125 if len(result.skipped) == result.testsRun else 0)
