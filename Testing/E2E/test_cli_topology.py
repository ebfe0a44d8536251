# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""End to end: `pvg topology` on the shipped contour stacks (counts, ranking, report, mesh,
choice of another candidate), on the liver label map of libcgal-demo cut every 8 mm (skipped
when absent), and bad input: exit 2 with one line naming the slice and contour, nothing written.

Run by CTest (e2e.cli.topology) with PVG_BIN, PVG_SOURCE_DIR, PVG_TEST_TMP and
PVG_CGAL_DEMO_DATA set. Reads meshes with vtkmodules (never `import vtk`).
"""
import json
import math
import os
import shutil
import subprocess
import tempfile
import time
import unittest

from pvg_e2e import open_edges

PVG = os.environ.get("PVG_BIN", "pvg")
SOURCE = os.environ.get("PVG_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
CONTOURS = os.path.join(SOURCE, "Data", "Contours")
CGAL = os.environ.get("PVG_CGAL_DEMO_DATA", "")


def run(*args):
    return subprocess.run([PVG, *args], capture_output=True, text=True, timeout=300)


class TopologyTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        base = os.environ.get("PVG_TEST_TMP") or tempfile.gettempdir()
        cls.tmp = os.path.join(base, "e2e-cli-topology")
        shutil.rmtree(cls.tmp, ignore_errors=True)
        os.makedirs(cls.tmp)

    def out(self, name):
        return os.path.join(self.tmp, name)

    def test_count(self):
        result = run("topology", os.path.join(CONTOURS, "siblings-3-6.json"), "--count")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("3 and 6 contours, 3 singular points, 2100 candidates", result.stdout)
        result = run("topology", os.path.join(CONTOURS, "siblings-3-6.json"), "--count", "--singularities", "5")
        self.assertIn("5 singular points, 3612 candidates", result.stdout)

    def test_branch_report_and_mesh(self):
        report, mesh = self.out("branch.json"), self.out("branch.vtp")
        result = run("topology", os.path.join(CONTOURS, "vessel-branch.json"), "--top", "3",
                     "--report", report, "--mesh", mesh, "--rank", "dissertation")
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(report) as f:
            data = json.load(f)
        branch = data["interspaces"][1]
        self.assertEqual(branch["contours"], [1, 2])
        self.assertEqual(branch["singular_points"], 1)
        self.assertEqual(branch["candidates"], 3)
        self.assertEqual(len(branch["top"]), 3)
        self.assertEqual(branch["top"][0]["operators"]["upper"], ["E1_SI(0,1)"])
        self.assertEqual(branch["top"][0]["correspondence"], [["0", "0+1"]])
        objectives = [c["objective"] for c in branch["top"]]
        self.assertEqual(objectives, sorted(objectives))
        self.assertEqual(data["mesh"]["euler_characteristic"], 2)
        polys, edges = open_edges(mesh)
        self.assertGreater(polys, 1000)
        self.assertEqual(edges, 0)

    def test_choose_another_and_handle(self):
        mesh, report = self.out("handle.vtp"), self.out("handle.json")
        result = run("topology", os.path.join(CONTOURS, "handle.json"), "--mesh", mesh, "--report", report,
                     "--smoothing", "interpolating")
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(report) as f:
            data = json.load(f)
        self.assertEqual(data["mesh"]["euler_characteristic"], 0)  # a handle: genus 1
        self.assertEqual(open_edges(mesh)[1], 0)
        # Rank 1 of the second interspace: one contour vanishes instead of joining: genus 0.
        result = run("topology", os.path.join(CONTOURS, "handle.json"), "--choose", "0,1", "--report", report,
                     "--mesh", mesh, "--rank", "dissertation")
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(report) as f:
            data = json.load(f)
        self.assertEqual(data["interspaces"][1]["chosen"], 1)
        self.assertEqual(data["mesh"]["euler_characteristic"], 2)

    def test_evidence_ranking(self):
        # A small section under the next slice's contour: joined (one component) by evidence,
        # capped (two components) by the dissertation's ranking.
        def circle(cx, r, n):
            return [[cx + r * math.cos(2 * math.pi * i / n), r * math.sin(2 * math.pi * i / n)] for i in range(n)]
        stack = {"slices": [{"z": 0, "contours": [circle(0, 10, 40), circle(17, 2.5, 24)]},
                            {"z": 6, "contours": [circle(3, 17, 60)]}, {"z": 12, "contours": [circle(3, 15, 60)]}]}
        path = self.out("lobe.json")
        with open(path, "w") as f:
            json.dump(stack, f)
        components = {}
        for rank in ("evidence", "dissertation"):
            report, mesh = self.out("lobe-%s.json" % rank), self.out("lobe-%s.vtp" % rank)
            result = run("topology", path, "--rank", rank, "--report", report, "--mesh", mesh)
            self.assertEqual(result.returncode, 0, result.stderr)
            with open(report) as f:
                data = json.load(f)
            self.assertEqual(data["ranking"], rank)
            self.assertEqual(data["components"], data["mesh"]["components"])
            self.assertEqual(data["stack_candidates"][0]["components"], data["components"])
            self.assertFalse(data["mesh"]["self_intersecting"])
            components[rank] = data["components"]
        self.assertEqual(components, {"evidence": 1, "dissertation": 2})
        result = run("topology", path, "--rank", "owada")
        self.assertEqual(result.returncode, 2)
        self.assertIn("evidence or dissertation", result.stderr)

    def test_long_contours_and_limits(self):
        # 300 points: the default smoothing used to abort inside vtkLoopSubdivisionFilter.
        def circle(r, n):
            return [[r * math.cos(2 * math.pi * i / n), r * math.sin(2 * math.pi * i / n)] for i in range(n)]
        path, mesh = self.out("long.json"), self.out("long.vtp")
        with open(path, "w") as f:
            json.dump({"slices": [{"z": 0, "contours": [circle(10, 300)]}, {"z": 4, "contours": [circle(9, 280)]}]}, f)
        result = run("topology", path, "--mesh", mesh)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(open_edges(mesh)[1], 0)
        # Subdivisions beyond 6 are refused before any work, nothing written.
        os.remove(mesh)
        result = run("topology", path, "--mesh", mesh, "--subdivisions", "8")
        self.assertEqual(result.returncode, 2)
        self.assertIn("at most 6 subdivision levels", result.stderr)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
        self.assertFalse(os.path.exists(mesh))
        # A device that never ends and a contour of 200,000 points: each refused within the
        # 20 s that issue 9 allows a bad input (per run: three runs together took 20.6 s on
        # the loaded 2-core machine, mostly start-up).
        def refused(path, message):
            start = time.monotonic()
            result = run("topology", path, "--count")
            self.assertLess(time.monotonic() - start, 20.0)
            self.assertEqual(result.returncode, 2)
            self.assertIn(message, result.stderr)

        refused("/dev/urandom", "larger than 64 MiB")
        big = self.out("big.json")
        with open(big, "w") as f:
            json.dump({"slices": [{"z": 0, "contours": [circle(100, 200000)]}]}, f)
        refused(big, "200000 points; at most 20000 per slice")
        with open(big, "w") as f:
            json.dump({"slices": [{"z": 0, "contours": [circle(100, 3000)]}]}, f)
        refused(big, "3000 points; at most 2000 per contour")

    def test_liver_every_8_mm(self):
        liver = os.path.join(CGAL, "liver.inr.gz")
        if not os.path.exists(liver):
            self.skipTest("liver.inr.gz not found (PVG_CGAL_DEMO_DATA; Utilities: pvg_fetch_cgal_demo_data)")
        mesh, report, stack = self.out("liver.vtp"), self.out("liver.json"), self.out("liver-stack.json")
        result = run("topology", "--from-labels", liver, "--every-mm", "8", "--mesh", mesh, "--report", report,
                     "--contours-out", stack)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(report) as f:
            data = json.load(f)
        self.assertGreater(len(data["slices"]), 20)
        self.assertTrue(data["mesh"]["closed"])
        self.assertEqual(data["mesh"]["euler_characteristic"], data["mesh"]["expected_euler_characteristic"])
        self.assertEqual(open_edges(mesh)[1], 0)
        # Issue 15's acceptance: the liver is one piece and the surface does not cross itself.
        self.assertEqual(data["mesh"]["components"], 1)
        self.assertFalse(data["mesh"]["self_intersecting"])
        # The cut stack replays as contour stack JSON.
        result = run("topology", stack, "--count")
        self.assertEqual(result.returncode, 0, result.stderr)

    def test_bad_input(self):
        cases = {
            "bowtie": ({"slices": [{"z": 0, "contours": [[[0, 0], [10, 10], [10, 0], [0, 10]]]}]},
                       "slice 0 (z 0), contour 0: self-intersecting"),
            "two-points": ({"slices": [{"z": 0, "contours": [[[0, 0], [1, 1]]]}]}, "contour 0: fewer than 3"),
            "crossing": ({"slices": [{"z": 1, "contours": [[[0, 0], [10, 0], [10, 10], [0, 10]],
                                                          [[5, 5], [15, 5], [15, 15], [5, 15]]]}]},
                         "slice 0 (z 1): contours 0 and 1 cross or touch"),
            "same-height": ({"slices": [{"z": 2, "contours": []}, {"z": 2, "contours": []}]},
                            "slices 0 and 1 are both at z 2"),
        }
        for name, (stack, message) in cases.items():
            path, mesh = self.out(name + ".json"), self.out(name + ".vtp")
            with open(path, "w") as f:
                json.dump(stack, f)
            result = run("topology", path, "--mesh", mesh)
            self.assertEqual(result.returncode, 2, name)
            self.assertIn(message, result.stderr, name)
            self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
            self.assertFalse(os.path.exists(mesh))
        result = run("topology", os.path.join(CONTOURS, "siblings-3-6.json"), "--max-candidates", "100")
        self.assertEqual(result.returncode, 2)
        self.assertIn("2,100 candidates", result.stderr)
        result = run("topology", os.path.join(CONTOURS, "handle.json"), "--choose", "0,7")
        self.assertEqual(result.returncode, 2)
        self.assertIn("no rank 7", result.stderr)


if __name__ == "__main__":
    unittest.main()
