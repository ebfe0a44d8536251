# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""End to end: `pvg knife` replays the scripts of Data/Knife (the shared pepper peeled; the
shipped sphere sliced, peeled, flapped and cut by a stroke) with every piece closed and the
volumes adding up to the model's, writes the kept and discarded pieces, a picture and a report;
bad input (an open mesh, a non-manifold one, gestures that never touch the model, a malformed
script) gets one line on stderr and exit 2, and nothing is written.

Run by CTest (e2e.cli.knife) with PVG_BIN and PVG_TEST_TMP set; the pepper case skips without
../shared/data.
"""
import json
import os
import subprocess
import tempfile
import unittest

from pvg_e2e import open_edges

PVG = os.environ.get("PVG_BIN", "pvg")
TMP = os.environ.get("PVG_TEST_TMP", tempfile.gettempdir())


def run(*args):
    return subprocess.run([PVG, *args], capture_output=True, text=True, timeout=300)


def locate(name):
    result = run("locate", name)
    return result.stdout.strip() if result.returncode == 0 else None


class CliKnife(unittest.TestCase):
    def setUp(self):
        self.work = tempfile.mkdtemp(dir=TMP, prefix="cli-knife-")
        self.sphere = locate("Knife/sphere.ply")
        self.assertIsNotNone(self.sphere, "Data/Knife/sphere.ply is shipped")

    def knife(self, model, how, what, *extra):
        out = os.path.join(self.work, "kept.vtp")
        thrown = os.path.join(self.work, "thrown.vtp")
        report = os.path.join(self.work, "r.json")
        result = run("knife", model, how, what, "--out", out, "--discarded", thrown,
                     "--report", report, *extra)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(report) as f:
            r = json.load(f)
        return r, out, thrown

    def check_pieces(self, r, out, thrown, deformed=False):
        for piece in r["pieces"]:
            self.assertTrue(piece["closed"])
            self.assertGreater(piece["triangles"], 0)
        cells, edges = open_edges(out)
        self.assertGreater(cells, 0)
        self.assertEqual(edges, 0)
        if not deformed:
            total = sum(p["volume"] for p in r["pieces"])
            self.assertAlmostEqual(total / r["original_volume"], 1.0, delta=1e-6)
            cells, edges = open_edges(thrown)
            self.assertGreater(cells, 0)
            self.assertEqual(edges, 0)
        self.assertIn("cut", r["timings_ms"])

    def test_pepper_peel(self):
        pepper = locate("pepper.ply")
        if not pepper:
            self.skipTest("../shared/data/pepper.ply is absent")
        png = os.path.join(self.work, "peel.png")
        r, out, thrown = self.knife(pepper, "--script", locate("Knife/pepper-peel.json"),
                                    "--png", png)
        self.assertEqual(r["mode"], "skin-peel")
        self.assertGreater(r["r"], 0)
        self.assertGreater(r["path_length"], 4 * r["r"])
        self.check_pieces(r, out, thrown)
        kept = [p for p in r["pieces"] if p["kept"]]
        gone = [p for p in r["pieces"] if not p["kept"]]
        self.assertLess(sum(p["volume"] for p in gone), 0.25 * sum(p["volume"] for p in kept))
        self.assertGreater(os.path.getsize(png), 1000)

    def test_sphere_slice_peel_flap_stroke(self):
        r, out, thrown = self.knife(self.sphere, "--script", locate("Knife/sphere-slice.json"))
        self.assertEqual(r["mode"], "normal")
        self.check_pieces(r, out, thrown)
        r, out, thrown = self.knife(self.sphere, "--script", locate("Knife/sphere-peel.json"))
        self.assertEqual(r["mode"], "skin-peel")
        self.assertAlmostEqual(r["r"], 0.15, delta=0.01)
        self.check_pieces(r, out, thrown)
        r, out, thrown = self.knife(self.sphere, "--script", locate("Knife/sphere-flap.json"))
        self.assertTrue(any(p["deformed"] for p in r["pieces"]))
        self.assertTrue(all(p["kept"] for p in r["pieces"]))
        self.assertGreater(r["cuts"][0]["deformation_angle"], 0.1)
        self.check_pieces(r, out, thrown, deformed=True)
        r, out, thrown = self.knife(self.sphere, "--stroke", locate("Knife/sphere-stroke.json"))
        self.assertEqual(r["mode"], "stroke")
        self.check_pieces(r, out, thrown)

    def refused(self, model, how, what, expected):
        out = os.path.join(self.work, "never.vtp")
        report = os.path.join(self.work, "never.json")
        result = run("knife", model, how, what, "--out", out, "--report", report)
        self.assertEqual(result.returncode, 2, result.stdout)
        lines = result.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, result.stderr)
        self.assertIn(expected, lines[0])
        self.assertFalse(os.path.exists(out))
        self.assertFalse(os.path.exists(report))
        self.assertEqual([f for f in os.listdir(self.work) if "pvg-tmp" in f], [])

    def test_bad_input(self):
        slice_script = locate("Knife/sphere-slice.json")
        bunny = locate("bunny.ply")
        if bunny:
            self.refused(bunny, "--script", slice_script, "not closed")
        # A tetrahedron with a fin on one edge: that edge is in three triangles.
        fin = os.path.join(self.work, "fin.ply")
        with open(fin, "w") as f:
            f.write("ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\n"
                    "property float z\nelement face 5\nproperty list uchar int vertex_indices\n"
                    "end_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 1 1\n"
                    "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n3 1 3 4\n")
        self.refused(fin, "--script", slice_script, "manifold")
        miss = os.path.join(self.work, "miss.json")
        with open(slice_script) as f:
            script = json.load(f)
        for event in script["events"]:
            if event["type"] != "move" and event["button"] == "left":
                event["x"], event["y"] = 5, 5  # off the sphere, in the corner
        script["events"] = [e for e in script["events"] if e["type"] != "move"]
        with open(miss, "w") as f:
            json.dump(script, f)
        self.refused(self.sphere, "--script", miss, "never touch the model")
        broken = os.path.join(self.work, "broken.json")
        with open(broken, "w") as f:
            f.write('{"camera": {"position": [0, 0, 1], "focal_point": [0, 0, 0], '
                    '"view_up": [0, 1, 0], "window_size": [600, 600]}, "events": ['
                    '{"t": 0, "type": "release", "button": "left", "x": 1, "y": 1}]}')
        self.refused(self.sphere, "--script", broken, "which is not down")
        with open(broken, "w") as f:
            f.write('{"camera": ')
        self.refused(self.sphere, "--script", broken, "not valid JSON")
        both = run("knife", self.sphere, "--script", slice_script, "--stroke", slice_script)
        self.assertEqual(both.returncode, 2)
        self.assertIn("either --stroke", both.stderr)


if __name__ == "__main__":
    unittest.main()
