# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""The sketch modeler from Python: a torus from two nested circles with vtkPVGSketchCreate,
a cut with vtkPVGSketchCut, undo bit for bit, and the surface chained into vtkmodules filters.
"""
import math
import unittest

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkFiltersCore import vtkPolyDataConnectivityFilter
from vtkmodules.vtkRenderingCore import vtkCamera as Camera

import pvg


def front_camera():
    camera = Camera()
    camera.SetPosition(0, 0, 5)
    camera.SetFocalPoint(0, 0, 0)
    camera.SetViewUp(0, 1, 0)
    camera.ParallelProjectionOn()
    camera.SetParallelScale(1.2)
    return camera


def circle(radius, points=96):
    stroke = pvg.vtkPVGStroke()
    stroke.SetCamera(front_camera(), 600, 600)
    for i in range(points):
        a = 2 * math.pi * i / points
        stroke.AddPoint(300 + 250 * radius * math.cos(a), 300 + 250 * radius * math.sin(a))
    return stroke


def states(model):
    image = vtkImageData()
    model.GetVolume(image)
    return vtk_to_numpy(image.GetPointData().GetScalars()).copy()


class SketchModel(unittest.TestCase):
    def test_torus_cut_and_undo(self):
        model = pvg.vtkPVGSketchModel()
        self.assertTrue(model.Initialize(96))
        self.assertFalse(model.Initialize(4))
        self.assertIn("outside [16, 512]", model.GetErrorMessage())
        self.assertTrue(model.Initialize(96))
        create = pvg.vtkPVGSketchCreate()
        create.AddContour(circle(0.7))
        create.AddContour(circle(0.3))
        self.assertTrue(create.Apply(model), create.GetErrorMessage())
        self.assertGreater(create.GetChangedVoxels(), 1000)
        torus = states(model)
        self.assertEqual(model.GetVoxel(48, 48, 48), 0)  # the hole

        surface = model.GetSurface()
        connectivity = vtkPolyDataConnectivityFilter()
        connectivity.SetInputData(surface)
        connectivity.SetExtractionModeToAllRegions()
        connectivity.Update()
        self.assertEqual(connectivity.GetNumberOfExtractedRegions(), 1)
        euler = surface.GetNumberOfPoints() - surface.GetNumberOfPolys() * 3 // 2 + surface.GetNumberOfPolys()
        self.assertEqual(euler, 0)

        cut = pvg.vtkPVGSketchCut()
        stroke = pvg.vtkPVGStroke()
        stroke.SetCamera(front_camera(), 600, 600)
        stroke.AddPoint(300, 20)
        stroke.AddPoint(300, 580)
        cut.SetStroke(stroke)
        self.assertTrue(cut.Apply(model), cut.GetErrorMessage())
        self.assertFalse(cut.GetDeactivated())
        self.assertLess(model.GetNumberOfActiveVoxels(), int((torus == 1).sum()))
        self.assertTrue(model.Undo())
        self.assertTrue((states(model) == torus).all())
        self.assertTrue(model.Redo())
        self.assertGreater(model.GetHistoryBytes(), 0)

        # A stroke beside the model changes nothing and says so.
        miss = pvg.vtkPVGStroke()
        miss.SetCamera(front_camera(), 600, 600)
        miss.AddPoint(10, 20)
        miss.AddPoint(10, 580)
        cut.SetStroke(miss)
        before = states(model)
        self.assertFalse(cut.Apply(model))
        self.assertIn("misses the model", cut.GetErrorMessage())
        self.assertTrue((states(model) == before).all())


if __name__ == "__main__":
    unittest.main()
