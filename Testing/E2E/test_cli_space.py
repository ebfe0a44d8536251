# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""End to end: meshes written for a volume are in its patient frame.

`pvg topology --from-labels` on the brain labels of the ITK example head writes its mesh in the
mask's LPS frame by default, in RAS with --space ras and in data coordinates with --space data;
each STL header names its space as 3D Slicer reads it. The three files hold the same mesh under
the mappings p = origin + D (x - origin) (LPS, with the direction `pvg info` reports) and
RAS = (-x, -y, z) of LPS. `pvg render --surface` of the LPS mesh draws it where the data one
is drawn. A bad --space exits 2 with one line and writes nothing.
"""
import json
import os
import shutil
import subprocess
import tempfile
import unittest

import numpy as np
from vtkmodules.vtkIOGeometry import vtkSTLReader
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.util.numpy_support import vtk_to_numpy

PVG = os.environ.get("PVG_BIN", "pvg")


def run(*args):
    return subprocess.run([PVG, *args], capture_output=True, text=True, timeout=300)


def locate(name):
    result = run("locate", name)
    return result.stdout.strip() if result.returncode == 0 else None


def points(path):
    reader = vtkSTLReader()
    reader.SetFileName(path)
    reader.Update()
    return vtk_to_numpy(reader.GetOutput().GetPoints().GetData()).astype(float)


def picture(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    return vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, -1)


class SpaceTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.brain = locate("KmeansTest_T1RawSkullStrip.nii.gz")
        cls.head = locate("KmeansTest_T1UCharRaw.nii.gz")
        base = os.environ.get("PVG_TEST_TMP") or tempfile.gettempdir()
        cls.tmp = os.path.join(base, "e2e-cli-space")
        shutil.rmtree(cls.tmp, ignore_errors=True)
        os.makedirs(cls.tmp)

    def setUp(self):
        if not self.brain or not self.head:
            self.skipTest("the ITK example head (insighttoolkit5-examples) is not installed")

    def out(self, name):
        return os.path.join(self.tmp, name)

    def mesh(self, name, *space):
        path = self.out(name)
        result = run("topology", "--from-labels", self.brain, "--every", "8", "--mesh", path, *space)
        self.assertEqual(result.returncode, 0, result.stderr)
        return path

    def test_lps_by_default_ras_and_data_on_request(self):
        lps, ras, data = self.mesh("lps.stl"), self.mesh("ras.stl", "--space", "ras"), self.mesh("data.stl", "--space", "data")
        with open(lps, "rb") as f:
            self.assertIn(b"SPACE=LPS", f.read(80))
        with open(ras, "rb") as f:
            self.assertIn(b"SPACE=RAS", f.read(80))
        with open(data, "rb") as f:
            self.assertNotIn(b"SPACE=", f.read(80))
        info = json.loads(run("info", self.brain).stdout)
        d = np.array(info["direction"], dtype=float).reshape(3, 3)
        o = np.array(info["origin"], dtype=float)
        x, p, r = points(data), points(lps), points(ras)
        self.assertEqual(x.shape, p.shape)
        np.testing.assert_allclose(p, o + (x - o) @ d.T, atol=1e-3)
        np.testing.assert_allclose(r, p * np.array([-1.0, -1.0, 1.0]), atol=1e-3)

    def test_render_maps_the_mesh_back(self):
        # The same view with the LPS mesh and with the data one: the same picture.
        lps, data = self.mesh("render-lps.stl"), self.mesh("render-data.stl", "--space", "data")
        shots = []
        for mesh in (lps, data):
            png = self.out(os.path.basename(mesh) + ".png")
            result = run("render", self.head, "--view", "left", "--surface", mesh, "--fade", "0.2",
                         "--size", "200x160", "--png", png)
            self.assertEqual(result.returncode, 0, result.stderr)
            shots.append(picture(png).astype(int))
        self.assertLessEqual(np.abs(shots[0] - shots[1]).max(), 2)

    def test_bad_space(self):
        path = self.out("never.stl")
        result = run("topology", "--from-labels", self.brain, "--every", "8", "--mesh", path, "--space", "world")
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertEqual(len(result.stderr.splitlines()), 1, result.stderr)
        self.assertIn("unknown space 'world' (expected lps, ras or data)", result.stderr)
        self.assertFalse(os.path.exists(path))


if __name__ == "__main__":
    unittest.main()
