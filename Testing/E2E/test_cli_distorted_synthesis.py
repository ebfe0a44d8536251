# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""End to end: `pvg synthesize --method patch` (distorted synthesis on ISIs) and `pvg stitch` on
real GIMP patterns.

Run by CTest (test e2e.cli.distorted-synthesis) with PVG_BIN set to the `pvg` executable and
PVG_TEST_TMP to a scratch folder. Checks the PNG and the ISI (.vtp: every point's colour is the
exemplar pixel its SourcePixel names; no resampling), the report (patches placed, seam cost,
seconds per stage), that a curvy field is followed, stitching of two overlapping crops (each
output pixel far from the overlap is its image's own pixel), and bad input: one line on stderr,
exit 2, nothing written. Skips when gimp-data's patterns are absent.
"""
import json
import os
import shutil
import subprocess
import tempfile
import unittest

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

PVG = os.environ.get("PVG_BIN", "pvg")
PATTERNS = "/usr/share/gimp/2.0/patterns"
PATTERN = os.path.join(PATTERNS, "Paper/crinklepaper.pat")  # 128 x 128 RGB


def save(value, path):
    with open(path, "w") as f:
        json.dump(value, f)


def load(path):
    with open(path) as f:
        return json.load(f)


def run(command, *args):
    return subprocess.run([PVG, command, *args], capture_output=True, text=True, timeout=180)


def read_pattern(path):
    """A GIMP pattern as a (height, width, channels) uint8 array, top row first."""
    with open(path, "rb") as f:
        data = f.read()
    header = int.from_bytes(data[0:4], "big")
    width = int.from_bytes(data[8:12], "big")
    height = int.from_bytes(data[12:16], "big")
    depth = int.from_bytes(data[16:20], "big")
    return np.frombuffer(data[header:header + width * height * depth], np.uint8).reshape(height, width, depth)


def write_png(pixels, path):
    height, width, depth = pixels.shape
    image = vtkImageData()
    image.SetDimensions(width, height, 1)
    array = numpy_to_vtk(np.ascontiguousarray(pixels[::-1]).reshape(-1, depth), deep=True)
    image.GetPointData().SetScalars(array)
    writer = vtkPNGWriter()
    writer.SetInputData(image)
    writer.SetFileName(path)
    writer.Write()


def read_png(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    nx, ny, _ = image.GetDimensions()
    return vtk_to_numpy(image.GetPointData().GetScalars()).reshape(ny, nx, -1)[::-1]


def read_points(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    return (vtk_to_numpy(data.GetPoints().GetData()), vtk_to_numpy(data.GetPointData().GetArray("Colors")),
            vtk_to_numpy(data.GetPointData().GetArray("SourcePixel")), data.GetNumberOfPolys())


@unittest.skipUnless(os.path.isfile(PATTERN), PATTERN + " is not installed (gimp-data)")
class DistortedSynthesisTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        base = os.environ.get("PVG_TEST_TMP") or tempfile.gettempdir()
        cls.tmp = os.path.join(base, "e2e-cli-distorted-synthesis")
        shutil.rmtree(cls.tmp, ignore_errors=True)
        os.makedirs(cls.tmp)

    def out(self, name):
        return os.path.join(self.tmp, name)

    def test_patch_no_resampling(self):
        png, vtp, report = self.out("patch.png"), self.out("patch.vtp"), self.out("patch.json")
        result = run("synthesize", "gimp:Paper/crinklepaper.pat", "--size", "160x120", "--method", "patch",
                     "--seed", "2", "--png", png, "--points", vtp, "--report", report)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(read_png(png).shape, (120, 160, 3))
        figures = load(report)
        self.assertGreater(figures["patches_placed"], 10)
        self.assertGreater(figures["refinement_patches"], 0)
        self.assertGreater(figures["seam_cost"], 0)
        self.assertGreater(figures["covered_fraction"], 0.99)
        for stage in ("distort", "match", "stitch", "merge", "shape"):
            self.assertGreaterEqual(figures["seconds_per_stage"][stage], 0)
        points, colours, source, polys = read_points(vtp)
        exemplar = read_pattern(PATTERN)
        self.assertEqual(len(points), figures["points"])
        self.assertGreater(polys, len(points))
        np.testing.assert_array_equal(colours, exemplar[source[:, 1], source[:, 0]])
        # No distortion: every point sits on an output pixel centre, and the PNG's pixel there is
        # the point's colour.
        np.testing.assert_array_equal(points[:, :2] % 1.0, 0.5)
        inside = (points[:, 0] < 160) & (points[:, 1] < 120) & (points[:, 0] > 0) & (points[:, 1] > 0)
        picture = read_png(png)
        xs, ys = points[inside, 0].astype(int), points[inside, 1].astype(int)
        np.testing.assert_array_equal(picture[ys, xs], colours[inside])

    def test_curvy_field_is_followed(self):
        curves = self.out("arcs.json")
        save({"curves": [[[0, 30], [80, 10], [160, 30]], [[0, 120], [80, 90], [160, 120]]],
              "orientation": "across"}, curves)
        report = self.out("curvy.json")
        result = run("synthesize", PATTERN, "--size", "160x140", "--method", "patch", "--curves", curves,
                     "--report", report, "--quality", "--png", self.out("curvy.png"))
        self.assertEqual(result.returncode, 0, result.stderr)
        agreement = load(report)["field_agreement"]
        self.assertGreater(agreement["fraction_within_10_percent_10_degrees"], 0.8)

    def test_pinned_rows(self):
        # The kiwi constraint (figure A.6): the exemplar's top rows along the first line, its
        # bottom rows along the second, nothing beyond them.
        curves = self.out("pinned.json")
        save({"curves": [[[0, 20], [160, 20]], [[0, 100], [160, 100]]], "rows": "pinned"}, curves)
        vtp, report = self.out("pinned.vtp"), self.out("pinned-report.json")
        result = run("synthesize", PATTERN, "--size", "160x120", "--method", "patch", "--curves", curves,
                     "--seed", "1", "--points", vtp, "--report", report)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(load(report)["field"], "curves, rows pinned")
        points, colours, source, _ = read_points(vtp)
        f = (points[:, 1] - 20.0) / 80.0
        rows = (source[:, 1] + 0.5) / 128.0
        self.assertEqual(int(np.count_nonzero((f < -0.01) | (f > 1.01))), 0)
        self.assertLess(rows[f < 0.1].mean(), 0.15)
        self.assertGreater(rows[f > 0.9].mean(), 0.85)
        bad = self.out("pinned-scale.json")
        save({"curves": [[[0, 20], [160, 20]], [[0, 100], [160, 100]]], "rows": "pinned", "scale": 2}, bad)
        self.assert_bad("synthesize", PATTERN, "--size", "160x120", "--method", "patch", "--curves", bad,
                        words=("pinned-scale.json", "pinned"))

    def test_stitch_two_crops(self):
        exemplar = read_pattern(PATTERN)
        a, b = self.out("a.png"), self.out("b.png")
        write_png(exemplar[0:80, 0:90], a)
        write_png(exemplar[20:100, 50:128], b)
        homography = self.out("h.json")
        save({"matrix": [[1, 0, 50], [0, 1, 20], [0, 0, 1]]}, homography)
        png, vtp, report = self.out("stitched.png"), self.out("stitched.vtp"), self.out("stitched.json")
        result = run("stitch", a, b, "--homography", homography, "--png", png, "--points", vtp, "--report", report)
        self.assertEqual(result.returncode, 0, result.stderr)
        picture = read_png(png)
        self.assertEqual(picture.shape, (100, 128, 3))
        figures = load(report)
        self.assertGreater(figures["graph_nodes"], 1000)
        self.assertGreater(figures["points_from_a"], 40 * 80)
        self.assertGreater(figures["points_from_b"], 30 * 80)
        # The crops come from one image: wherever either is drawn, the stitched picture is it.
        covered = picture[0:80, 0:50]
        np.testing.assert_array_equal(covered, exemplar[0:80, 0:50])
        np.testing.assert_array_equal(picture[80:100, 90:128], exemplar[80:100, 90:128])
        np.testing.assert_array_equal(picture[20:100, 50:128][40:, 40:], exemplar[20:100, 50:128][40:, 40:])
        self.assertEqual(figures["cut_cost"], 0.0)  # identical pixels overlap: a free seam

    def assert_bad(self, command, *args, words=()):
        png = self.out("bad.png")
        if os.path.exists(png):
            os.remove(png)
        result = run(command, *args, "--png", png)
        self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
        lines = result.stderr.splitlines()
        self.assertEqual(len(lines), 1, result.stderr)
        self.assertTrue(lines[0].startswith("pvg: " + command + ": "), lines[0])
        for word in words:
            self.assertIn(word, lines[0])
        self.assertFalse(os.path.exists(png), "nothing written")

    def test_bad_input(self):
        patch = ("--method", "patch")
        self.assert_bad("synthesize", self.out("missing.png"), "--size", "64x64", *patch, words=("missing.png",))
        self.assert_bad("synthesize", "gimp:Nowhere/none.pat", "--size", "64x64", *patch, words=("not installed",))
        self.assert_bad("synthesize", PATTERN, "--size", "0x0", *patch, words=("--size",))
        crossing = self.out("crossing.json")
        save({"curves": [[[0, 0], [64, 64]], [[0, 64], [64, 0]]]}, crossing)
        self.assert_bad("synthesize", PATTERN, "--size", "64x64", *patch, "--curves", crossing,
                        words=("crossing.json", "cross"))
        zero = self.out("zero.json")
        save({"scale": 0, "angle": 0}, zero)
        self.assert_bad("synthesize", PATTERN, "--size", "64x64", *patch, "--field", zero, words=("zero.json", "scale"))
        broken = self.out("broken.json")
        with open(broken, "w") as f:
            f.write('{"curves": [[[0, 1]')
        self.assert_bad("synthesize", PATTERN, "--size", "64x64", *patch, "--curves", broken,
                        words=("broken.json", "JSON"))
        self.assert_bad("synthesize", PATTERN, "--size", "64x64", *patch, "--curves", crossing, "--field", zero,
                        words=("--curves", "--field"))
        self.assert_bad("synthesize", PATTERN, "--size", "64x64", *patch, "--patch-size", "2", words=("--patch-size",))
        self.assert_bad("synthesize", PATTERN, "--size", "64x64", *patch, "--points", self.out("bad.obj"),
                        words=(".vtp",))
        a = self.out("a.png")
        write_png(read_pattern(PATTERN)[0:40, 0:40], a)
        self.assert_bad("stitch", a, a, words=("--homography",))
        singular = self.out("singular.json")
        save({"matrix": [[1, 0, 0], [1, 0, 0], [0, 0, 1]]}, singular)
        self.assert_bad("stitch", a, a, "--homography", singular, words=("singular",))
        self.assert_bad("stitch", a, a, "--homography", broken, words=("broken.json",))
        shift = self.out("shift.json")
        save({"matrix": [[1, 0, 5], [0, 1, 0], [0, 0, 1]]}, shift)
        self.assert_bad("stitch", a, self.out("missing.png"), "--homography", shift, words=("missing.png",))


if __name__ == "__main__":
    unittest.main()
