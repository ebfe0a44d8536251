# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""PVG::DistortedSynthesis from Python: a GIMP pattern (vtkPVGGimpPatternReader) cropped by a
vtkmodules filter, turned into an ISI (vtkPVGImageToISI), synthesized with a curvy field
(vtkPVGDistortedSynthesis), and two ISIs stitched (vtkPVGISISeam). Every output point's colour is
its source pixel's; same seed, same points; bad input gets an error message and empty output.
Exits 125 (skipped) when gimp-data's patterns are not installed.
"""
import json
import os
import sys
import unittest

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkObject
from vtkmodules.vtkImagingCore import vtkExtractVOI

import pvg

PATTERN = "/usr/share/gimp/2.0/patterns/Stone/granite1.pat"
CURVES = {"curves": [[[0, 10], [60, 25], [120, 10]], [[0, 90], [60, 70], [120, 90]]],
          "orientation": "across"}


def exemplar():
    reader = pvg.vtkPVGGimpPatternReader()
    reader.SetFileName(PATTERN)
    crop = vtkExtractVOI()
    crop.SetInputConnection(reader.GetOutputPort())
    crop.SetVOI(0, 63, 0, 63, 0, 0)
    crop.Update()
    return crop


def top_down(image):
    nx, ny, _ = image.GetDimensions()
    scalars = vtk_to_numpy(image.GetPointData().GetScalars())
    return scalars.reshape(ny, nx, -1)[::-1]


class DistortedSynthesisPython(unittest.TestCase):
    def synthesize(self, seed, curves=CURVES):
        crop = exemplar()
        synthesis = pvg.vtkPVGDistortedSynthesis()
        synthesis.SetInputConnection(crop.GetOutputPort())
        synthesis.SetOutputSize(120, 100)
        synthesis.SetPatchSize(24)
        synthesis.SetSeed(seed)
        synthesis.SetCurvesJson(json.dumps(curves))
        synthesis.Update()
        return crop.GetOutput(), synthesis

    def test_points_are_exemplar_pixels(self):
        image, synthesis = self.synthesize(3)
        self.assertEqual(synthesis.GetErrorMessage(), "")
        out = synthesis.GetOutput()
        self.assertGreater(out.GetNumberOfPoints(), 5000)
        self.assertGreater(out.GetNumberOfPolys(), 5000)
        colours = vtk_to_numpy(out.GetPointData().GetArray("Colors")).reshape(out.GetNumberOfPoints(), -1)
        source = vtk_to_numpy(out.GetPointData().GetArray("SourcePixel"))
        pixels = top_down(image)
        np.testing.assert_array_equal(colours, pixels[source[:, 1], source[:, 0]])
        covered = out.GetFieldData().GetArray("CoveredFraction").GetValue(0)
        self.assertGreater(covered, 0.99)
        self.assertGreater(out.GetFieldData().GetArray("CoveringPatches").GetValue(0), 5)

    def test_same_seed_same_points(self):
        _, a = self.synthesize(4)
        _, b = self.synthesize(4)
        pa = vtk_to_numpy(a.GetOutput().GetPoints().GetData())
        pb = vtk_to_numpy(b.GetOutput().GetPoints().GetData())
        np.testing.assert_array_equal(pa, pb)

    def test_seam_stitches_two_isis(self):
        crop = exemplar()
        left = pvg.vtkPVGImageToISI()
        left.SetInputConnection(crop.GetOutputPort())
        left.Update()
        right = pvg.vtkPVGImageToISI()
        right.SetInputConnection(crop.GetOutputPort())
        right.Update()
        moved = right.GetOutput().NewInstance()
        moved.DeepCopy(right.GetOutput())
        points = moved.GetPoints()
        for i in range(points.GetNumberOfPoints()):
            x, y, z = points.GetPoint(i)
            points.SetPoint(i, x + 40.25, y + 0.25, z)
        seam = pvg.vtkPVGISISeam()
        seam.SetInputConnection(left.GetOutputPort())
        seam.SetNewData(moved)
        seam.Update()
        self.assertEqual(seam.GetErrorMessage(), "")
        out = seam.GetOutput()
        n = out.GetNumberOfPoints()
        self.assertGreater(n, 64 * 64 + 64 * 30)
        self.assertLess(n, 2 * 64 * 64)
        self.assertGreater(out.GetFieldData().GetArray("GraphNodes").GetValue(0), 500)

    def test_pinned_rows(self):
        # The kiwi constraint: the 64-row exemplar's top rows on the first line, bottom rows on
        # the second, nothing beyond.
        pinned = {"curves": [[[0, 10], [120, 10]], [[0, 90], [120, 90]]], "rows": "pinned"}
        _, synthesis = self.synthesize(2, pinned)
        self.assertEqual(synthesis.GetErrorMessage(), "")
        out = synthesis.GetOutput()
        y = vtk_to_numpy(out.GetPoints().GetData())[:, 1]
        rows = (vtk_to_numpy(out.GetPointData().GetArray("SourcePixel"))[:, 1] + 0.5) / 64.0
        f = (y - 10.0) / 80.0
        self.assertEqual(int(np.count_nonzero((f < -0.01) | (f > 1.01))), 0)
        self.assertLess(rows[f < 0.1].mean(), 0.15)
        self.assertGreater(rows[f > 0.9].mean(), 0.85)

    def test_bad_input(self):
        vtkObject.GlobalWarningDisplayOff()
        _, synthesis = self.synthesize(0, {"curves": [[[0, 10], [120, 90]], [[0, 90], [120, 10]]]})
        vtkObject.GlobalWarningDisplayOn()
        self.assertIn("cross", synthesis.GetErrorMessage())
        self.assertEqual(synthesis.GetOutput().GetNumberOfPoints(), 0)


if __name__ == "__main__":
    if not os.path.isfile(PATTERN):
        print("skipped: " + PATTERN + " is not installed (gimp-data)")
        sys.exit(125)
    unittest.main()
