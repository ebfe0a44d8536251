# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""End to end: `pvg synthesize` on a real GIMP pattern and on the ITK example cryosection.

Run by CTest (test e2e.cli.synthesize) with PVG_BIN set to the `pvg` executable and
PVG_TEST_TMP to a scratch folder. Checks the PNG (size; every colour occurs in the exemplar),
the report, that the same seed gives the same bytes, the coarse preview, and bad input: one
line on stderr, exit 2, nothing written. Tests whose data is absent skip.
"""
import json
import os
import shutil
import subprocess
import tempfile
import unittest

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

PVG = os.environ.get("PVG_BIN", "pvg")
PATTERN = "/usr/share/gimp/2.0/patterns/Stone/granite1.pat"


def run(*args):
    return subprocess.run([PVG, *args], capture_output=True, text=True, timeout=120)


def read_png(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    nx, ny, _ = image.GetDimensions()
    scalars = vtk_to_numpy(image.GetPointData().GetScalars())
    return nx, ny, scalars.reshape(nx * ny, -1)


def pattern_colours(path):
    data = open(path, "rb").read()
    header = int.from_bytes(data[0:4], "big")
    depth = int.from_bytes(data[16:20], "big")
    pixels = data[header:]
    return {tuple(pixels[i:i + depth]) for i in range(0, len(pixels) - depth + 1, depth)}


class SynthesizeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        base = os.environ.get("PVG_TEST_TMP") or tempfile.gettempdir()
        cls.tmp = os.path.join(base, "e2e-cli-synthesize")
        shutil.rmtree(cls.tmp, ignore_errors=True)
        os.makedirs(cls.tmp)

    def require(self, path):
        if not os.path.exists(path):
            self.skipTest(path + " is not installed")
        return path

    def out(self, name):
        return os.path.join(self.tmp, name)

    def test_pattern(self):
        pattern = self.require(PATTERN)
        png, report = self.out("granite.png"), self.out("granite.json")
        result = run("synthesize", pattern, "--size", "160x120", "--seed", "3", "--png", png, "--report", report)
        self.assertEqual(result.returncode, 0, result.stderr)
        figures = json.load(open(report))
        self.assertEqual(figures["size"], [160, 120])
        self.assertEqual(figures["exemplar_size"], [100, 100])
        self.assertEqual(len(figures["seconds_per_level"]), 3)
        self.assertLess(figures["largest_copy_share"], 0.25)
        nx, ny, pixels = read_png(png)
        self.assertEqual((nx, ny), (160, 120))
        colours = pattern_colours(pattern)
        # Every output pixel is an exemplar pixel (grey pattern: one channel).
        self.assertTrue(all(tuple(p) in colours for p in pixels))
        # The same seed gives the same bytes; another seed another image.
        again = self.out("granite-again.png")
        self.assertEqual(run("synthesize", pattern, "--size", "160x120", "--seed", "3", "--png", again).returncode, 0)
        self.assertEqual(open(png, "rb").read(), open(again, "rb").read())
        other = self.out("granite-other.png")
        self.assertEqual(run("synthesize", pattern, "--size", "160x120", "--seed", "4", "--png", other).returncode, 0)
        self.assertNotEqual(open(png, "rb").read(), open(other, "rb").read())

    def test_compare(self):
        pattern = self.require(PATTERN)
        compare = self.out("compare.png")
        result = run("synthesize", pattern, "--size", "160x120", "--compare", compare)
        self.assertEqual(result.returncode, 0, result.stderr)
        # The 100x100 exemplar, an 8 px gap, the 160x120 result.
        self.assertEqual(read_png(compare)[:2], (100 + 8 + 160, 120))

    def test_coarse_preview(self):
        pattern = self.require(PATTERN)
        png = self.out("coarse.png")
        result = run("synthesize", pattern, "--size", "300x300", "--level", "coarse", "--png", png)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(read_png(png)[:2], (75, 75))

    def test_head_slice_quality(self):
        head = self.require("/usr/share/doc/insighttoolkit5-examples/examples/Data/VisibleWomanHeadSlice.png")
        report = self.out("head.json")
        result = run("synthesize", head, "--size", "150x150", "--report", report, "--quality")
        self.assertEqual(result.returncode, 0, result.stderr)
        figures = json.load(open(report))
        self.assertLessEqual(figures["energy"], figures["leave_one_out_energy"])

    def assert_bad(self, *args, words=()):
        png = self.out("bad.png")
        if os.path.exists(png):
            os.remove(png)
        result = run("synthesize", *args, "--png", png)
        self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
        lines = result.stderr.splitlines()
        self.assertEqual(len(lines), 1, result.stderr)
        self.assertTrue(lines[0].startswith("pvg: synthesize: "), lines[0])
        for word in words:
            self.assertIn(word, lines[0])
        self.assertFalse(os.path.exists(png), "nothing written")
        self.assertEqual([f for f in os.listdir(self.tmp) if f.startswith("bad")], [])

    def test_bad_input(self):
        missing = self.out("missing.png")
        self.assert_bad(missing, "--size", "64x64", words=("missing.png", "cannot open"))
        notpng = self.out("notpng.png")
        open(notpng, "w").write("not an image")
        self.assert_bad(notpng, "--size", "64x64", words=("not a PNG",))
        notpat = self.out("notpat.pat")
        open(notpat, "wb").write(b"\0" * 40)
        self.assert_bad(notpat, "--size", "64x64", words=("GIMP pattern",))
        self.assert_bad(self.out("a.jpg"), "--size", "64x64", words=(".pat",))
        if os.path.exists(PATTERN):
            self.assert_bad(PATTERN, "--size", "0x64", words=("--size",))
            self.assert_bad(PATTERN, words=("--size",))
            self.assert_bad(PATTERN, "--size", "64x64", "--method", "tiles", words=("--method", "tiles"))
            self.assert_bad(PATTERN, "--size", "64x64", "--curves", "c.json", words=("--curves", "--method patch"))
            self.assert_bad(PATTERN, "--size", "64x64", "--seed", "-1", words=("--seed",))
        tiny = self.out("tiny.pat")
        header = (25).to_bytes(4, "big") + (1).to_bytes(4, "big") + (8).to_bytes(4, "big") + (8).to_bytes(4, "big")
        open(tiny, "wb").write(header + (3).to_bytes(4, "big") + b"GPAT" + b"\0" + bytes(8 * 8 * 3))
        self.assert_bad(tiny, "--size", "64x64", words=("at least",))


if __name__ == "__main__":
    unittest.main()
