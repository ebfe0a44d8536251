# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""PVG filters chain with vtkmodules filters: a stroke's sweep lattice probes a volume.

A sphere is sampled into a volume; a circle drawn around its silhouette is swept into the
data with vtkPVGStrokeSweep, and vtkProbeFilter samples the volume on the lattice. Every
lattice column (one ray through the stroke) must pass close to the sphere's surface.
"""
import math
import sys
import unittest

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkSphere
from vtkmodules.vtkFiltersCore import vtkProbeFilter
from vtkmodules.vtkImagingHybrid import vtkSampleFunction

import pvg

RADIUS = 30.0
WINDOW = 400
DISTANCE = 300.0
VIEW_ANGLE = 30.0


def camera_json():
    return ('{"position":[0,0,%g],"focal_point":[0,0,0],"view_up":[0,1,0],'
            '"view_angle":%g,"window_size":[%d,%d]}' % (DISTANCE, VIEW_ANGLE, WINDOW, WINDOW))


def silhouette_stroke(clockwise=True):
    """The circle the sphere's outline projects to, in display pixels."""
    # Perspective silhouette of a sphere: angular radius asin(R / d).
    half = math.radians(VIEW_ANGLE / 2)
    pixels = math.tan(math.asin(RADIUS / DISTANCE)) / math.tan(half) * WINDOW / 2
    sign = -1.0 if clockwise else 1.0
    points = []
    for k in range(120):
        a = sign * 2 * math.pi * k / 120
        points.append("[%f,%f]" % (WINDOW / 2 + pixels * math.cos(a), WINDOW / 2 + pixels * math.sin(a)))
    return '{"camera":%s,"points":[%s]}' % (camera_json(), ",".join(points))


def sampled_sphere():
    sphere = vtkSphere()
    sphere.SetRadius(RADIUS)
    sample = vtkSampleFunction()
    sample.SetImplicitFunction(sphere)
    sample.SetModelBounds(-40, 40, -40, 40, -40, 40)
    sample.SetSampleDimensions(81, 81, 81)
    sample.ComputeNormalsOff()
    return sample


class StrokeSweepPipeline(unittest.TestCase):
    def test_lattice_columns_touch_the_sphere(self):
        stroke = pvg.vtkPVGStroke()
        self.assertTrue(stroke.SetFromJSON(silhouette_stroke()), stroke.GetErrorMessage())
        self.assertTrue(stroke.IsClosed())
        self.assertTrue(stroke.IsClockwise())

        volume = sampled_sphere()
        sweep = pvg.vtkPVGStrokeSweep()
        sweep.SetInputConnection(volume.GetOutputPort())
        sweep.SetStroke(stroke)
        probe = vtkProbeFilter()
        probe.SetInputConnection(sweep.GetOutputPort())
        probe.SetSourceConnection(volume.GetOutputPort())
        probe.PassPointArraysOn()  # keep the lattice normals beside the probed values
        probe.Update()
        self.assertEqual(sweep.GetErrorMessage(), "")

        lattice = probe.GetOutput()
        nx, ny, nz = lattice.GetDimensions()
        self.assertEqual(nz, 1)
        self.assertGreater(nx, 10)
        self.assertGreater(ny, 50)
        step = lattice.GetFieldData().GetArray("LatticeStep").GetValue(0)
        self.assertAlmostEqual(step, 0.003 * math.sqrt(3 * 80.0 ** 2), places=9)

        # The sampled function is |x|^2 - R^2; along each ray its minimum is where the ray
        # comes closest to the centre: at the silhouette that is the sphere's surface.
        values = vtk_to_numpy(lattice.GetPointData().GetArray("scalars")).reshape(ny, nx)
        closest = np.sqrt(values.min(axis=1) + RADIUS ** 2)
        np.testing.assert_allclose(closest, RADIUS, atol=1.0)

        # A clockwise stroke has its inside on the right: the normals point at the view axis.
        points = vtk_to_numpy(lattice.GetPoints().GetData()).reshape(ny, nx, 3)
        normals = vtk_to_numpy(lattice.GetPointData().GetNormals()).reshape(ny, nx, 3)
        middle = nx // 2
        radial = points[:, middle, :2] / np.linalg.norm(points[:, middle, :2], axis=1)[:, None]
        inward = -(normals[:, middle, :2] * radial).sum(axis=1)
        self.assertGreater(inward.min(), 0.9)

    def test_bad_stroke_gives_empty_output_and_message(self):
        stroke = pvg.vtkPVGStroke()
        self.assertFalse(stroke.SetFromJSON('{"camera":{}, "points":[]}'))
        self.assertIn("camera", stroke.GetErrorMessage())
        stroke.SetFromJSON(silhouette_stroke())
        stroke.Initialize()
        stroke.AddPoint(10, 10)
        volume = sampled_sphere()  # keep a reference: an output port does not own its producer
        sweep = pvg.vtkPVGStrokeSweep()
        sweep.SetInputConnection(volume.GetOutputPort())
        sweep.SetStroke(stroke)
        sweep.Update()
        self.assertEqual(sweep.GetOutput().GetNumberOfPoints(), 0)
        self.assertIn("at least 2", sweep.GetErrorMessage())


if __name__ == "__main__":
    from vtkmodules.vtkCommonCore import vtkObject
    vtkObject.GlobalWarningDisplayOff()  # the bad-input test provokes vtkErrorMacro on purpose
    result = unittest.main(exit=False).result
    sys.exit(0 if result.wasSuccessful() else 1)
