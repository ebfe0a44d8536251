# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""End to end: `pvg render` of the ITK example head writes a PNG in which the head is visible,
and a camera JSON that reproduces the image; bad input exits 2 with one line.

Run by CTest (e2e.cli.render) under Xvfb with PVG_BIN and PVG_TEST_TMP set. Reads PNGs with
vtkmodules (never `import vtk`).
"""
import json
import os
import shutil
import subprocess
import tempfile
import unittest

import numpy as np
from pvg_e2e import read_png

PVG = os.environ.get("PVG_BIN", "pvg")


def run(*args):
    return subprocess.run([PVG, *args], capture_output=True, text=True, timeout=300)



class RenderTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        found = run("locate", "KmeansTest_T1UCharRaw.nii.gz")
        cls.head = found.stdout.strip() if found.returncode == 0 else None
        base = os.environ.get("PVG_TEST_TMP") or tempfile.gettempdir()
        cls.tmp = os.path.join(base, "e2e-cli-render")
        shutil.rmtree(cls.tmp, ignore_errors=True)
        os.makedirs(cls.tmp)

    def setUp(self):
        if not self.head:
            self.skipTest("the ITK example head (insighttoolkit5-examples) is not installed")
        if not os.environ.get("DISPLAY"):
            self.skipTest("no X display: run under xvfb-run")

    def out(self, name):
        return os.path.join(self.tmp, name)

    def test_head_is_visible_and_the_camera_reproduces_it(self):
        png, camera = self.out("left.png"), self.out("left.json")
        result = run("render", self.head, "--view", "left", "--size", "640x480", "--png", png,
                     "--camera-out", camera)
        self.assertEqual(result.returncode, 0, result.stderr)
        image = read_png(png)
        self.assertEqual(image.shape[:2], (480, 640))
        background = image[0:20, 0:20].reshape(-1, 3).mean(axis=0)
        centre = image[160:320, 213:427].reshape(-1, 3)
        differs = (np.abs(centre - background).sum(axis=1) > 60).mean()
        self.assertGreater(differs, 0.5, "the head fills the middle of the picture")
        skin = ((centre[:, 0] > centre[:, 2] + 20) & (centre[:, 0] > 80)).mean()
        self.assertGreater(skin, 0.3, "in the mri-head preset's skin tones")
        with open(camera) as f:
            cam = json.load(f)
        self.assertEqual(cam["window_size"], [640, 480])
        again = self.out("again.png")
        result = run("render", self.head, "--camera", camera, "--png", again)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertLessEqual(np.abs(read_png(again) - image).max(), 2, "the camera reproduces the image")

    def test_views_differ(self):
        left, top = self.out("l.png"), self.out("s.png")
        self.assertEqual(run("render", self.head, "--view", "left", "--size", "320x240", "--png", left).returncode, 0)
        self.assertEqual(run("render", self.head, "--view", "superior", "--size", "320x240", "--png", top).returncode, 0)
        self.assertGreater(np.abs(read_png(left) - read_png(top)).mean(), 5)

    def assert_bad(self, *args):
        result = run("render", *args)
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertEqual(len(result.stderr.splitlines()), 1, result.stderr)
        return result.stderr

    def test_bad_input(self):
        png = self.out("never.png")
        self.assertIn("view", self.assert_bad(self.head, "--view", "sideways", "--png", png))
        self.assertIn("--png", self.assert_bad(self.head))
        self.assertIn("size", self.assert_bad(self.head, "--size", "10", "--png", png))
        self.assertIn("no-such", self.assert_bad(self.head, "--tf", "no-such-preset", "--png", png))
        self.assertIn("missing.nii", self.assert_bad(self.out("missing.nii"), "--png", png))
        self.assertIn("folder", self.assert_bad(self.head, "--png", "/nonexistent-folder/x.png"))
        self.assertFalse(os.path.exists(png))


if __name__ == "__main__":
    unittest.main()
