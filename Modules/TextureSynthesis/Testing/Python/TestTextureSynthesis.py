# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""PVG::TextureSynthesis from Python: a GIMP pattern read by vtkPVGGimpPatternReader, synthesized
by vtkPVGTextureSynthesis, chained with a vtkmodules filter; every output pixel is a copy of the
reference pixel its source map names; same seed, same bytes; bad input gets an error message.
Exits 125 (skipped) when gimp-data's patterns are not installed.
"""
import os
import sys
import unittest

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkObject
from vtkmodules.vtkImagingCore import vtkExtractVOI

import pvg

PATTERN = "/usr/share/gimp/2.0/patterns/Wood/wood2.pat"


class TextureSynthesisPython(unittest.TestCase):
    def synthesize(self, seed):
        reader = pvg.vtkPVGGimpPatternReader()
        reader.SetFileName(PATTERN)
        crop = vtkExtractVOI()  # a vtkmodules filter upstream: a rectangle of the pattern
        crop.SetInputConnection(reader.GetOutputPort())
        crop.SetVOI(10, 89, 5, 84, 0, 0)
        synthesis = pvg.vtkPVGTextureSynthesis()
        synthesis.SetInputConnection(crop.GetOutputPort())
        synthesis.SetOutputSize(96, 80)
        synthesis.SetSeed(seed)
        synthesis.Update()
        self.assertEqual(synthesis.GetErrorMessage(), "")
        crop.Update()
        return crop.GetOutput(), synthesis.GetOutput()

    def test_pixels_copy_their_sources(self):
        ref, out = self.synthesize(5)
        self.assertEqual(out.GetDimensions(), (96, 80, 1))
        colours = vtk_to_numpy(out.GetPointData().GetArray("Colors")).reshape(80, 96, 3)
        source = vtk_to_numpy(out.GetPointData().GetArray("SourceMap")).reshape(80, 96, 2)
        nx, ny, _ = ref.GetDimensions()
        reference = vtk_to_numpy(ref.GetPointData().GetScalars()).reshape(ny, nx, 3)
        self.assertTrue((source[..., 0] >= 0).all() and (source[..., 0] < nx).all())
        self.assertTrue((source[..., 1] >= 0).all() and (source[..., 1] < ny).all())
        np.testing.assert_array_equal(colours, reference[source[..., 1], source[..., 0]])
        # Mixed from many places: more than a handful of distinct source offsets.
        offsets = set(map(tuple, (source - np.stack(np.meshgrid(np.arange(96), np.arange(80)), -1)).reshape(-1, 2)))
        self.assertGreater(len(offsets), 20)

    def test_same_seed_same_bytes(self):
        _, a = self.synthesize(7)
        _, b = self.synthesize(7)
        _, c = self.synthesize(8)
        ca = vtk_to_numpy(a.GetPointData().GetArray("Colors"))
        self.assertTrue(np.array_equal(ca, vtk_to_numpy(b.GetPointData().GetArray("Colors"))))
        self.assertFalse(np.array_equal(ca, vtk_to_numpy(c.GetPointData().GetArray("Colors"))))

    def test_bad_input(self):
        vtkObject.GlobalWarningDisplayOff()
        reader = pvg.vtkPVGGimpPatternReader()
        reader.SetFileName("/nonexistent/none.pat")
        synthesis = pvg.vtkPVGTextureSynthesis()
        synthesis.SetInputConnection(reader.GetOutputPort())
        synthesis.Update()
        self.assertIn("cannot open", reader.GetErrorMessage())
        self.assertEqual(synthesis.GetOutput().GetNumberOfPoints(), 0)
        vtkObject.GlobalWarningDisplayOn()


if __name__ == "__main__":
    if not os.path.exists(PATTERN):
        print("skipped: %s (gimp-data) is not installed" % PATTERN)
        sys.exit(125)
    result = unittest.main(exit=False).result
    sys.exit(0 if result.wasSuccessful() else 1)
