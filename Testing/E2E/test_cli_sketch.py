# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""End to end: `pvg sketch` replays the example scripts of Data/Sketch: a torus (one closed
surface of genus 1), a hollow sphere (two closed surfaces), a tube; writes surface, volume and
report; refuses bad input (a stroke that misses the model, a self-crossing contour, an
extrusion with no surface under it) with exit 2 and one line on stderr, writing nothing.

Run by CTest (e2e.cli.sketch) with PVG_BIN, PVG_SOURCE_DIR and PVG_TEST_TMP set.
"""
import copy
import json
import os
import subprocess
import tempfile
import unittest

from vtkmodules.vtkIOXML import vtkXMLImageDataReader, vtkXMLPolyDataReader
from vtkmodules.util.numpy_support import vtk_to_numpy

PVG = os.environ.get("PVG_BIN", "pvg")
SOURCE = os.environ.get("PVG_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
SCRIPTS = os.path.join(SOURCE, "Data", "Sketch")


def run(*args):
    return subprocess.run([PVG, *args], capture_output=True, text=True, timeout=300)


def script(name):
    with open(os.path.join(SCRIPTS, name)) as f:
        return json.load(f)


class SketchTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(dir=os.environ.get("PVG_TEST_TMP"))

    def path(self, name):
        return os.path.join(self.tmp, name)

    def replay(self, name, *extra):
        report = self.path(name + ".report.json")
        result = run("sketch", os.path.join(SCRIPTS, name), "--report", report, *extra)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(report) as f:
            return json.load(f)

    def test_torus_is_one_closed_surface_of_genus_one(self):
        surface, volume = self.path("torus.vtp"), self.path("torus.vti")
        report = self.replay("torus.json", "--surface", surface, "--volume", volume)
        self.assertEqual(report["surface"]["components"], 1)
        self.assertEqual(report["surface"]["euler_characteristic"], 0)
        self.assertTrue(report["surface"]["closed"])
        self.assertEqual(report["surface"]["genus"], 1)
        self.assertEqual(report["operations"][0]["op"], "create")
        self.assertGreater(report["operations"][0]["total_ms"], 0)
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(surface)
        reader.Update()
        self.assertEqual(reader.GetOutput().GetNumberOfPolys(), report["surface"]["triangles"])
        image = vtkXMLImageDataReader()
        image.SetFileName(volume)
        image.Update()
        self.assertEqual(image.GetOutput().GetDimensions(), (256, 256, 256))
        self.assertAlmostEqual(image.GetOutput().GetOrigin()[0], -1.0)
        states = vtk_to_numpy(image.GetOutput().GetPointData().GetScalars())
        self.assertEqual(int((states == 1).sum()), report["active_voxels"])

    def test_hollow_sphere_is_two_closed_surfaces(self):
        report = self.replay("hollow-sphere.json")
        self.assertEqual(report["surface"]["components"], 2)
        self.assertTrue(report["surface"]["closed"])
        self.assertEqual(report["surface"]["component_euler"], [2, 2])
        self.assertEqual([op["op"] for op in report["operations"]],
                         ["create", "deactivate", "extrude", "reactivate"])
        self.assertEqual(report["operations"][2]["detail"], "loop")
        self.assertEqual(report["deactivated_voxels"], 0)

    def test_tube_and_extrusions(self):
        report = self.replay("tube.json")
        self.assertEqual(report["surface"]["components"], 1)
        self.assertEqual(report["surface"]["euler_characteristic"], 0)
        add = self.replay("extrude-add.json")
        dig = self.replay("extrude-dig.json")
        self.assertEqual(add["operations"][1]["detail"], "add")
        self.assertEqual(dig["operations"][1]["detail"], "dig")
        created = add["operations"][0]["changed_voxels"]
        self.assertGreater(add["active_voxels"], created)
        self.assertLess(dig["active_voxels"], created)

    def test_undo_restores_the_model(self):
        data = script("torus.json")
        data["operations"] += [copy.deepcopy(data["operations"][0]), {"op": "undo"}]
        data["operations"][1]["strokes"] = data["operations"][1]["strokes"][:1]  # fill the hole
        changed = self.path("undo.json")
        with open(changed, "w") as f:
            json.dump(data, f)
        plain, undone = self.path("plain.vti"), self.path("undone.vti")
        self.assertEqual(run("sketch", os.path.join(SCRIPTS, "torus.json"), "--volume", plain).returncode, 0)
        result = run("sketch", changed, "--volume", undone)
        self.assertEqual(result.returncode, 0, result.stderr)
        voxels = []
        for name in (plain, undone):
            image = vtkXMLImageDataReader()
            image.SetFileName(name)
            image.Update()
            voxels.append(vtk_to_numpy(image.GetOutput().GetPointData().GetScalars()))
        self.assertTrue((voxels[0] == voxels[1]).all())

    def bad(self, data, expect):
        name = self.path("bad.json")
        with open(name, "w") as f:
            json.dump(data, f)
        surface = self.path("bad.vtp")
        result = run("sketch", name, "--surface", surface)
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
        self.assertIn(expect, result.stderr)
        self.assertFalse(os.path.exists(surface))

    def test_bad_input_exits_2_and_writes_nothing(self):
        cut = script("cut.json")
        miss = copy.deepcopy(cut)
        for p in miss["operations"][1]["stroke"]["points"]:
            p[0] = 20.0  # far left of the sphere, going up: nothing on its left
        self.bad(miss, "misses the model")
        crossing = copy.deepcopy(cut)
        pts = crossing["operations"][0]["strokes"][0]["points"]
        pts[10], pts[40] = pts[40], pts[10]
        self.bad(crossing, "crosses itself")
        nothing = script("extrude-add.json")
        for p in nothing["operations"][1]["contour"]["points"]:
            p[0] += 220.0  # beside the sphere
            p[1] += 220.0
        self.bad(nothing, "not on the model")
        self.bad({"operations": [{"op": "twist"}]}, "unknown op")
        result = run("sketch", self.path("missing.json"))
        self.assertEqual(result.returncode, 2)


if __name__ == "__main__":
    unittest.main()
