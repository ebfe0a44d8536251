# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""End to end: `pvg catch` catches the brain of the ITK example head from the stroke shipped
in Data/Strokes, writes mask (with the head's header), surface and report, and refuses bad
input with exit 2 and one line on stderr, writing nothing.

Run by CTest (e2e.cli.catch) with PVG_BIN, PVG_SOURCE_DIR and PVG_TEST_TMP set. Reads NIfTI
with vtkmodules (never `import vtk`: it would load VTK's Qt5 support).
"""
import json
import os
import shutil
import subprocess
import tempfile
import unittest

from vtkmodules.vtkIOImage import vtkNIFTIImageReader
from vtkmodules.util.numpy_support import vtk_to_numpy

PVG = os.environ.get("PVG_BIN", "pvg")
SOURCE = os.environ.get("PVG_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
STROKE = os.path.join(SOURCE, "Data", "Strokes", "head-brain-left.json")


def run(*args):
    return subprocess.run([PVG, *args], capture_output=True, text=True, timeout=300)


def locate(name):
    result = run("locate", name)
    return result.stdout.strip() if result.returncode == 0 else None


def voxels(path):
    reader = vtkNIFTIImageReader()
    reader.SetFileName(path)
    reader.Update()
    return vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())


class CatchTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.head = locate("KmeansTest_T1UCharRaw.nii.gz")
        cls.brain = locate("KmeansTest_T1RawSkullStrip.nii.gz")
        base = os.environ.get("PVG_TEST_TMP") or tempfile.gettempdir()
        cls.tmp = os.path.join(base, "e2e-cli-catch")
        shutil.rmtree(cls.tmp, ignore_errors=True)
        os.makedirs(cls.tmp)

    def setUp(self):
        if not self.head or not self.brain:
            self.skipTest("the ITK example head (insighttoolkit5-examples) is not installed")

    def out(self, name):
        return os.path.join(self.tmp, name)

    def stroke(self):
        with open(STROKE) as f:
            return json.load(f)

    def write_stroke(self, name, stroke):
        path = self.out(name)
        with open(path, "w") as f:
            json.dump(stroke, f)
        return path

    def assert_bad_input(self, args, *words):
        mask = self.out("never.nii.gz")
        result = run("catch", *args, "--mask", mask)
        self.assertEqual(result.returncode, 2, result.stderr)
        lines = result.stderr.splitlines()
        self.assertEqual(len(lines), 1, result.stderr)
        for word in words:
            self.assertIn(word, lines[0])
        self.assertEqual(result.stdout, "")
        self.assertFalse(os.path.exists(mask), "nothing is written on bad input")
        self.assertEqual([f for f in os.listdir(self.tmp) if "pvg-tmp" in f], [])

    def test_catches_the_brain(self):
        mask, surface, report = self.out("brain.nii.gz"), self.out("brain.vtp"), self.out("report.json")
        result = run("catch", self.head, "--stroke", STROKE, "--mask", mask, "--surface", surface,
                     "--report", report)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("caught", result.stdout)
        with open(report) as f:
            figures = json.load(f)
        for key in ("voxels", "volume_mm3", "volume_ml", "path_points", "timings_ms", "bounds", "q"):
            self.assertIn(key, figures)
        self.assertGreater(figures["path_points"], 100)
        self.assertAlmostEqual(figures["volume_mm3"], figures["voxels"] * 12.0, places=3)  # 2x2x3 mm
        for stage in ("sweep", "silhouette", "depth", "constraints", "segmentation", "solid", "surface", "total"):
            self.assertIn(stage, figures["timings_ms"])
        caught, brain = voxels(mask) > 0, voxels(self.brain) > 0
        self.assertEqual(int(caught.sum()), figures["voxels"])
        dice = 2.0 * (caught & brain).sum() / (caught.sum() + brain.sum())
        self.assertGreaterEqual(dice, 0.85)
        # The mask keeps the head's header, so it overlays it in other tools.
        head_info = json.loads(run("info", self.head).stdout)
        mask_info = json.loads(run("info", mask).stdout)
        for key in ("dimensions", "spacing", "origin", "direction"):
            self.assertEqual(mask_info[key], head_info[key], key)
        mesh = json.loads(run("info", surface).stdout)
        self.assertGreater(mesh["polys"], 1000)

    def test_a_picture_of_stroke_and_result(self):
        surface = self.out("for-picture.vtp")
        self.assertEqual(run("catch", self.head, "--stroke", STROKE, "--surface", surface).returncode, 0)
        png = self.out("caught.png")
        result = run("render", self.head, "--stroke", STROKE, "--surface", surface, "--fade", "0.2",
                     "--png", png)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertGreater(os.path.getsize(png), 10000)

    def test_keep_holes_gives_the_raw_region(self):
        # By default the region is solid (closed and filled, then the dark layer at its boundary
        # peeled); --keep-holes returns what region merging caught: nearly all of it lies in the
        # solid region (all but the peeled layer), and it differs from it.
        solid, raw = self.out("solid.nii.gz"), self.out("raw.nii.gz")
        self.assertEqual(run("catch", self.head, "--stroke", STROKE, "--mask", solid).returncode, 0)
        result = run("catch", self.head, "--stroke", STROKE, "--keep-holes", "--mask", raw)
        self.assertEqual(result.returncode, 0, result.stderr)
        solid_voxels, raw_voxels = voxels(solid) > 0, voxels(raw) > 0
        self.assertNotEqual(int(raw_voxels.sum()), int(solid_voxels.sum()))
        self.assertLess(int((raw_voxels & ~solid_voxels).sum()), 0.1 * int(raw_voxels.sum()),
                        "the solid region holds nearly all of the raw one")
        self.assertIn("--keep-holes", run("catch", "--help").stdout)
        # --no-peel keeps the dark boundary layer that the default peels: a superset, larger.
        kept = self.out("kept.nii.gz")
        result = run("catch", self.head, "--stroke", STROKE, "--no-peel", "--mask", kept)
        self.assertEqual(result.returncode, 0, result.stderr)
        kept_voxels = voxels(kept) > 0
        self.assertGreater(int(kept_voxels.sum()), int(solid_voxels.sum()))
        self.assertEqual(int((solid_voxels & ~kept_voxels).sum()), 0, "the peel only removes")

    def test_correction_strokes(self):
        # Adding the same stroke changes nothing; subtracting it removes everything it caught.
        add = self.out("added.nii.gz")
        self.assertEqual(run("catch", self.head, "--stroke", STROKE, "--add", STROKE, "--mask", add).returncode, 0)
        once = self.out("once.nii.gz")
        self.assertEqual(run("catch", self.head, "--stroke", STROKE, "--mask", once).returncode, 0)
        self.assertEqual(int((voxels(add) > 0).sum()), int((voxels(once) > 0).sum()))
        gone = self.out("gone.nii.gz")
        result = run("catch", self.head, "--stroke", STROKE, "--subtract", STROKE, "--mask", gone)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertLess(int((voxels(gone) > 0).sum()), 0.05 * int((voxels(once) > 0).sum()))

    def test_bad_strokes(self):
        stroke = self.stroke()
        one = dict(stroke, points=stroke["points"][:1])
        self.assert_bad_input([self.head, "--stroke", self.write_stroke("one.json", one)], "at least 2")
        away = dict(stroke, points=[[x + 5000, y] for x, y in stroke["points"]])
        self.assert_bad_input([self.head, "--stroke", self.write_stroke("away.json", away)], "misses the volume")
        camera = dict(stroke["camera"], position=stroke["camera"]["focal_point"][:])
        camera["position"][0] += 1.0  # just beside the centre: inside the head
        inside = dict(stroke, camera=camera)
        self.assert_bad_input([self.head, "--stroke", self.write_stroke("inside.json", inside)], "inside the volume")
        # A camera file is not a stroke.
        self.assert_bad_input([self.head, "--stroke", self.write_stroke("camera.json", stroke["camera"])], "camera")
        self.assert_bad_input([self.head, "--stroke", self.out("missing.json")], "missing.json")
        self.assert_bad_input([self.head], "--stroke")
        self.assert_bad_input([self.head, "--stroke", STROKE, "--q", "-3"], "--q")

    def test_bad_volumes(self):
        constant = self.out("constant.vti")
        from vtkmodules.vtkCommonDataModel import vtkImageData
        from vtkmodules.vtkIOXML import vtkXMLImageDataWriter
        image = vtkImageData()
        image.SetDimensions(128, 128, 62)
        image.SetSpacing(2, 2, 3)
        image.SetOrigin(0, 254, 0)
        image.AllocateScalars(3, 1)  # unsigned char
        image.GetPointData().GetScalars().Fill(9)
        writer = vtkXMLImageDataWriter()
        writer.SetFileName(constant)
        writer.SetInputData(image)
        writer.Write()
        self.assert_bad_input([constant, "--stroke", STROKE], "constant")
        empty = self.out("empty.nii.gz")
        open(empty, "w").close()
        self.assert_bad_input([empty, "--stroke", STROKE], "empty.nii.gz")

    def test_existing_output_survives_a_failed_catch(self):
        mask = self.out("precious.nii.gz")
        with open(mask, "w") as f:
            f.write("precious")
        stroke = self.stroke()
        away = dict(stroke, points=[[x + 5000, y] for x, y in stroke["points"]])
        result = run("catch", self.head, "--stroke", self.write_stroke("away2.json", away), "--mask", mask)
        self.assertEqual(result.returncode, 2)
        with open(mask) as f:
            self.assertEqual(f.read(), "precious")


if __name__ == "__main__":
    unittest.main()
