# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""vtkPVGVolumeScene and vtkPVGTransferFunctionPreset from Python, rendering offscreen."""
import os
import sys
import unittest

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkCommonCore import vtkObject
from vtkmodules.vtkImagingCore import vtkRTAnalyticSource
from vtkmodules.vtkRenderingCore import (vtkRenderWindow, vtkRenderer, vtkVolumeProperty,
                                         vtkWindowToImageFilter)

import pvg


def analytic_volume():
    source = vtkRTAnalyticSource()
    source.SetWholeExtent(-20, 20, -20, 20, -20, 20)
    source.Update()
    image = vtkImageData()
    image.DeepCopy(source.GetOutput())
    return image


class VolumeScenePython(unittest.TestCase):
    def test_presets_by_name(self):
        preset = pvg.vtkPVGTransferFunctionPreset()
        self.assertTrue(preset.Load("mri-head"), preset.GetErrorMessage())
        self.assertEqual(preset.GetName(), "mri-head")
        prop = vtkVolumeProperty()
        preset.ApplyTo(prop, 0.0, 255.0)
        self.assertEqual(prop.GetRGBTransferFunction(0).GetRange(), (0.0, 255.0))
        self.assertFalse(preset.Load("no-such-preset"))
        self.assertEqual(preset.GetName(), "mri-head")

    def test_scene_renders_something_in_the_middle(self):
        scene = pvg.vtkPVGVolumeScene()
        scene.SetInputData(analytic_volume())
        self.assertTrue(scene.LoadPreset("grey-ramp"))
        scene.Update()
        renderer = vtkRenderer()
        renderer.SetBackground(0, 0, 0)
        renderer.AddVolume(scene.GetVolume())
        window = vtkRenderWindow()
        window.SetOffScreenRendering(1)
        window.SetSize(160, 120)
        window.AddRenderer(renderer)
        self.assertTrue(scene.SetAnatomicalView(renderer.GetActiveCamera(), "superior", 160, 120))
        direction = np.subtract(renderer.GetActiveCamera().GetFocalPoint(),
                                renderer.GetActiveCamera().GetPosition())
        self.assertLess(direction[2], 0, "superior looks down the z axis")
        self.assertFalse(scene.SetAnatomicalView(renderer.GetActiveCamera(), "sideways", 160, 120))
        window.Render()
        grab = vtkWindowToImageFilter()
        grab.SetInput(window)
        grab.Update()
        pixels = vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars()).reshape(120, 160, -1)
        centre = pixels[40:80, 60:100, :3].astype(float)
        corner = pixels[:10, :10, :3].astype(float)
        self.assertGreater(centre.mean(), 20.0, "the volume is visible in the middle")
        self.assertLess(corner.mean(), 5.0, "the background stays black")


if __name__ == "__main__":
    if not os.environ.get("DISPLAY"):
        print("skipped: no X display (Debian's VTK renders through GLX; run under xvfb-run)")
        sys.exit(125)
    vtkObject.GlobalWarningDisplayOff()  # bad names are tried on purpose
    result = unittest.main(exit=False).result
    sys.exit(0 if result.wasSuccessful() else 1)
