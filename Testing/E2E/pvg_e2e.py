# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""What the end-to-end tests share: finding the default head, reading PNGs, running pvg-studio.

Imported by the test scripts beside it (Python puts a script's folder on sys.path). Reads PNGs
with vtkmodules, never `import vtk`, which maps Debian's Qt5 VTK support into the process.
"""
import os
import subprocess
import tempfile
import unittest

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkFiltersCore import vtkFeatureEdges
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

HEAD_NAME = "KmeansTest_T1UCharRaw.nii.gz"
ITK_EXAMPLES = "/usr/share/doc/insighttoolkit5-examples/examples/Data"


def find_head():
    """The default head as pvg::DefaultHeadVolume finds it: PVG_DATA_PATH, then the ITK examples."""
    folders = [f for f in os.environ.get("PVG_DATA_PATH", "").split(":") if f]
    folders.append(ITK_EXAMPLES)
    for folder in folders:
        path = os.path.join(folder, HEAD_NAME)
        if os.path.isfile(path):
            return path
    return None


def read_png(path):
    """The PNG as an int array of RGB, rows from top to bottom (VTK's start at the bottom)."""
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    scalars = image.GetPointData().GetScalars()
    pixels = vtk_to_numpy(scalars).reshape(height, width, scalars.GetNumberOfComponents())
    return pixels[::-1, :, :3].astype(int)


class StudioTestCase(unittest.TestCase):
    """Runs pvg-studio (PVG_STUDIO_BIN) on the xcb platform with a scratch folder per test."""

    folder_prefix = "studio-"

    def setUp(self):
        self.binary = os.environ.get("PVG_STUDIO_BIN")
        if not self.binary or not os.path.exists(self.binary):
            self.skipTest("PVG_STUDIO_BIN does not name the pvg-studio binary")
        base = os.environ.get("PVG_TEST_TMP") or None
        if base:
            os.makedirs(base, exist_ok=True)
        self.folder = tempfile.mkdtemp(prefix=self.folder_prefix, dir=base)
        self.env = dict(os.environ, QT_QPA_PLATFORM=os.environ.get("QT_QPA_PLATFORM", "xcb"))

    def run_studio(self, *args):
        return subprocess.run([self.binary, *args], env=self.env, capture_output=True, text=True,
                              timeout=180)


def open_edges(path):
    """A .vtp mesh's polygons and its open edges (boundary or non-manifold): (polys, edges).
    A closed manifold surface has none."""
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    edges = vtkFeatureEdges()
    edges.SetInputConnection(reader.GetOutputPort())
    edges.BoundaryEdgesOn()
    edges.NonManifoldEdgesOn()
    edges.FeatureEdgesOff()
    edges.ManifoldEdgesOff()
    edges.Update()
    return reader.GetOutput().GetNumberOfPolys(), edges.GetOutput().GetNumberOfCells()
