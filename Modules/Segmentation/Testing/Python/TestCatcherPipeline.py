# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""The volume catcher's filters one by one from Python, chained with vtkmodules filters:
sweep -> silhouette coefficient -> stroke depth -> constraints -> constrained SRM, on the ITK
example head with the stroke shipped in Data/Strokes; then the convenience filter. Exits 125
(skipped) when the head is not installed.
"""
import os
import sys
import unittest

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkObject
from vtkmodules.vtkFiltersCore import vtkPolyDataNormals
from vtkmodules.vtkFiltersGeneral import vtkDiscreteFlyingEdges3D

import pvg

DATA = "/usr/share/doc/insighttoolkit5-examples/examples/Data"
HEAD = os.path.join(DATA, "KmeansTest_T1UCharRaw.nii.gz")
BRAIN = os.path.join(DATA, "KmeansTest_T1RawSkullStrip.nii.gz")
STROKE = os.path.join(os.path.dirname(__file__), "..", "..", "..", "..", "Data", "Strokes",
                      "head-brain-left.json")


def dice(a, b):
    return 2.0 * (a & b).sum() / (a.sum() + b.sum())


class CatcherPipeline(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.reader = pvg.vtkPVGVolumeReader()
        cls.reader.SetFileName(HEAD)
        brain = pvg.vtkPVGVolumeReader()
        brain.SetFileName(BRAIN)
        brain.Update()
        cls.brain = vtk_to_numpy(brain.GetOutput().GetPointData().GetScalars()) > 0
        cls.stroke = pvg.vtkPVGStroke()
        assert cls.stroke.Load(STROKE), cls.stroke.GetErrorMessage()
        cls.preset = pvg.vtkPVGTransferFunctionPreset()
        assert cls.preset.Load("mri-head")

    def test_filters_chain(self):
        sweep = pvg.vtkPVGStrokeSweep()
        sweep.SetInputConnection(self.reader.GetOutputPort())
        sweep.SetStroke(self.stroke)
        silhouette = pvg.vtkPVGSilhouetteCoefficient()
        silhouette.SetInputConnection(sweep.GetOutputPort())
        silhouette.SetSourceConnection(self.reader.GetOutputPort())
        silhouette.SetPreset(self.preset)
        depth = pvg.vtkPVGStrokeDepth()
        depth.SetInputConnection(silhouette.GetOutputPort())
        constraints = pvg.vtkPVGStrokeConstraints()
        constraints.SetInputConnection(depth.GetOutputPort())
        constraints.SetStroke(self.stroke)
        srm = pvg.vtkPVGStatisticalRegionMerging()
        srm.SetInputConnection(self.reader.GetOutputPort())
        srm.SetConstraintsConnection(constraints.GetOutputPort())
        srm.SetQ(32)
        surface = vtkDiscreteFlyingEdges3D()  # a vtkmodules filter downstream
        surface.SetInputConnection(srm.GetOutputPort())
        surface.SetValue(0, 1)
        normals = vtkPolyDataNormals()
        normals.SetInputConnection(surface.GetOutputPort())
        normals.Update()

        s = vtk_to_numpy(silhouette.GetOutput().GetPointData().GetArray("Silhouette"))
        self.assertTrue(((s >= 0) & (s <= 1)).all())
        path = depth.GetOutput()
        self.assertEqual(path.GetNumberOfPoints(), sweep.GetOutput().GetDimensions()[1])
        labels = vtk_to_numpy(constraints.GetOutput().GetPointData().GetArray("Constraint"))
        self.assertEqual(set(np.unique(labels)), {1, 2})
        self.assertEqual((labels == 1).sum(), (labels == 2).sum())
        self.assertGreater(normals.GetOutput().GetNumberOfPolys(), 1000)
        # Without clipping to the stroke and without the background seeds outside it, the
        # filters alone give the dissertation's method; it still finds most of the brain.
        mask = vtk_to_numpy(srm.GetOutput().GetPointData().GetScalars()) > 0
        self.assertGreater((mask & self.brain).sum() / self.brain.sum(), 0.8)

    def test_convenience_filter(self):
        catcher = pvg.vtkPVGVolumeCatcher()
        catcher.SetInputConnection(self.reader.GetOutputPort())
        catcher.SetStroke(self.stroke)
        catcher.SetPreset(self.preset)
        catcher.Update()
        self.assertEqual(catcher.GetErrorMessage(), "")
        mask = vtk_to_numpy(catcher.GetMask().GetPointData().GetScalars()) > 0
        self.assertGreaterEqual(dice(mask, self.brain), 0.85)
        self.assertEqual(catcher.GetVoxelCount(), mask.sum())
        self.assertAlmostEqual(catcher.GetVolumeMM3(), mask.sum() * 12.0)
        self.assertGreater(catcher.GetSurface().GetNumberOfPolys(), 1000)
        self.assertIn("segmentation", catcher.GetTimingsJSON())


if __name__ == "__main__":
    if not os.path.exists(HEAD) or not os.path.exists(BRAIN):
        print("skipped: the ITK example head (insighttoolkit5-examples) is not installed")
        sys.exit(125)
    vtkObject.GlobalWarningDisplayOff()
    result = unittest.main(exit=False).result
    sys.exit(0 if result.wasSuccessful() else 1)
