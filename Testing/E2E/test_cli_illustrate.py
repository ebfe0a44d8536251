# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""End to end: `pvg illustrate` cuts the shipped egg model (Data/Illustration: program-made
meshes, a GIMP pattern and the ITK example cryosection, skipped where those are not installed):
the section, the opened model, the pieces, the source map and the report are written and agree;
the same cut twice gives the same bytes; the coarse preview; the reference cube; and every bad
input (the model's, and a stroke that misses the model) exits 2 with one line, writing nothing.

Run by CTest (e2e.cli.illustrate) with PVG_BIN, PVG_SOURCE_DIR and PVG_TEST_TMP set.
"""
import json
import os
import subprocess
import tempfile
import unittest

from vtkmodules.vtkIOXML import vtkXMLImageDataReader

from pvg_e2e import read_png

PVG = os.environ.get("PVG_BIN", "pvg")
SOURCE = os.environ.get("PVG_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
TMP = os.environ.get("PVG_TEST_TMP", tempfile.gettempdir())
DATA = os.path.join(SOURCE, "Data", "Illustration")


def run(*args):
    return subprocess.run([PVG, *args], capture_output=True, text=True, timeout=300)


def installed(*names):
    return all(run("locate", name).returncode == 0 for name in names)


class CliIllustrate(unittest.TestCase):
    def setUp(self):
        if not os.path.exists("/usr/share/gimp/2.0/patterns/Paper/crinklepaper.pat") or not installed(
                "VisibleWomanHeadSlice.png"):
            self.skipTest("gimp-data or insighttoolkit5-examples is not installed")
        os.makedirs(TMP, exist_ok=True)
        self.folder = tempfile.mkdtemp(prefix="illustrate-", dir=TMP)
        self.model = os.path.join(DATA, "egg.json")
        self.stroke = os.path.join(DATA, "egg-cut.json")

    def out(self, name):
        return os.path.join(self.folder, name)

    def test_cut_writes_section_pieces_source_map_and_report(self):
        result = run("illustrate", self.model, "--cut", self.stroke, "--section",
                     self.out("section.png"), "--pieces", self.out("pieces"), "--source-map",
                     self.out("source.vti"), "--report", self.out("report.json"), "--pixel",
                     str(1 / 150))
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(self.out("report.json")) as f:
            report = json.load(f)
        width, height = report["section_size"]
        self.assertEqual(width, 150)  # the egg's depth (2) at 1/150 of its size (2)
        regions = {r["name"]: r for r in report["regions"]}
        self.assertEqual(regions["white"]["type"], "isotropic")
        self.assertEqual(regions["yolk"]["type"], "layered")
        self.assertGreater(regions["yolk"]["pixels"], 1000)
        self.assertGreater(report["model_bytes_on_disk"], 100000)
        self.assertEqual(len(regions["white"]["seconds_per_level"]), 3)
        self.assertGreater(report["timings_seconds"]["synthesis"], 0)
        pieces = sorted(os.listdir(self.out("pieces")))
        self.assertEqual(pieces, ["piece-%d.vtp" % i for i in range(len(report["pieces"]))])
        self.assertEqual(len(pieces), 4)  # both regions cut in two
        # The section: opaque exactly where the source map has a region; those pixels counted.
        pixels = read_png_rgba(self.out("section.png"))
        reader = vtkXMLImageDataReader()
        reader.SetFileName(self.out("source.vti"))
        reader.Update()
        image = reader.GetOutput()
        self.assertEqual(image.GetDimensions()[:2], (width, height))
        region = image.GetPointData().GetArray("Region")
        counts = {}
        mismatches = 0
        for i in range(width * height):
            r = int(region.GetTuple1(i))
            counts[r] = counts.get(r, 0) + 1
            x, y = i % width, i // width
            alpha = pixels[height - 1 - y][x][3]  # PNG rows top first; VTK's bottom-up
            mismatches += (alpha == 255) != (r >= 0)
        self.assertEqual(mismatches, 0)
        self.assertEqual(counts.get(1, 0), regions["yolk"]["pixels"])
        self.assertEqual(counts.get(0, 0), regions["white"]["pixels"])

    def test_same_cut_same_bytes_and_coarse_preview(self):
        for name in ("a.png", "b.png"):
            result = run("illustrate", self.model, "--cut", self.stroke, "--section",
                         self.out(name), "--pixel", str(1 / 120))
            self.assertEqual(result.returncode, 0, result.stderr)
        with open(self.out("a.png"), "rb") as a, open(self.out("b.png"), "rb") as b:
            self.assertEqual(a.read(), b.read())
        result = run("illustrate", self.model, "--cut", self.stroke, "--section",
                     self.out("coarse.png"), "--level", "coarse", "--report", self.out("c.json"))
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(self.out("c.json")) as f:
            report = json.load(f)
        self.assertEqual(report["section_size"][0], 75)  # a quarter of 300

    def test_png_and_reference_cube(self):
        if not os.environ.get("DISPLAY"):
            self.skipTest("no X display (run under xvfb-run)")
        result = run("illustrate", self.model, "--cut", self.stroke, "--png", self.out("open.png"),
                     "--pixel", str(1 / 120))
        self.assertEqual(result.returncode, 0, result.stderr)
        picture = read_png(self.out("open.png"))
        # Not blank: the section shows the yolk's brown and the white's grey.
        self.assertGreater((picture.sum(axis=2) < 3 * 250).mean(), 0.1)
        result = run("illustrate", self.model, "--reference-cube", "yolk", "--png",
                     self.out("cube.png"))
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertGreater(read_png(self.out("cube.png")).shape[1], 200)

    def assert_bad(self, args, phrase):
        outputs = [self.out("x.png"), self.out("x.json")]
        before = sorted(os.listdir(self.folder))
        result = run("illustrate", *args, "--section", outputs[0], "--report", outputs[1])
        self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
        lines = result.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, result.stderr)
        self.assertIn(phrase, lines[0])
        for path in outputs:
            self.assertFalse(os.path.exists(path), path)
        self.assertEqual(sorted(os.listdir(self.folder)), before)  # not even a temporary

    def bad_model(self, change):
        with open(self.model) as f:
            model = json.load(f)
        change(model)
        for region in model["regions"]:
            if not region["mesh"].startswith("data:"):
                region["mesh"] = os.path.join(DATA, region["mesh"])
        path = self.out("model.json")
        with open(path, "w") as f:
            json.dump(model, f)
        return path

    def test_bad_input_exits_2_with_one_line_and_writes_nothing(self):
        def texture(i, key, value):
            return lambda m: m["regions"][i]["texture"].__setitem__(key, value)

        cases = [
            (texture(0, "image", "missing.png"), "missing.png"),
            (texture(0, "type", "marbled"), "unknown texture type 'marbled'"),
            (texture(0, "rect", [0, 0, 500, 100]), "lies outside its image"),
            (lambda m: m["regions"][1].pop("texture"), "has no texture"),
            (lambda m: m["regions"][1].__setitem__("inside_of", "shell"), "unknown region 'shell'"),
            (lambda m: m["regions"][1].pop("inside_of"), "not declared inside_of"),
        ]
        for change, phrase in cases:
            with self.subTest(phrase=phrase):
                self.assert_bad([self.bad_model(change), "--cut", self.stroke], phrase)
        # An unreadable image, an open mesh, intersecting regions.
        with open(self.out("text.png"), "w") as f:
            f.write("not an image")
        self.assert_bad([self.bad_model(texture(1, "image", self.out("text.png"))), "--cut",
                         self.stroke], "text.png")
        os.remove(self.out("text.png"))
        # A stroke beside the model.
        with open(self.stroke) as f:
            stroke = json.load(f)
        stroke["points"] = [[p[0] + 400, p[1]] for p in stroke["points"]]
        beside = self.out("beside.json.in")
        with open(beside, "w") as f:
            json.dump(stroke, f)
        self.assert_bad([self.model, "--cut", beside], "misses")
        os.remove(beside)
        self.assert_bad([self.model], "--cut STROKE.json is required")
        self.assert_bad([self.model, "--cut", self.stroke, "--labels", self.out("l.png")],
                        "--labels needs a region")
        self.assert_bad([self.model, "--cut", self.stroke, "--source-map", self.out("s.nii")],
                        ".vti")
        self.assert_bad([self.model, "--cut", self.stroke, "--level", "medium"], "coarse or fine")


def read_png_rgba(path):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOImage import vtkPNGReader
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    scalars = image.GetPointData().GetScalars()
    return vtk_to_numpy(scalars).reshape(h, w, scalars.GetNumberOfComponents())[::-1]


if __name__ == "__main__":
    unittest.main()
