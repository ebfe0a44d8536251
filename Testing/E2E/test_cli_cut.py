# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""End to end: `pvg cut` splits the shared pepper by a stroke (every piece closed, volumes adding
up to the mesh's, caps labelled), the bunny after --close-holes, and refuses bad input (an open
mesh, a stroke that misses) with exit 2 and one line on stderr, writing nothing. Outputs are
checked before work (a report that is no .json, --out naming a file or a folder holding an
input, pieces of an earlier cut that would stay) and written all or nothing (a full disk leaves
no folder, no piece and no report).

Run by CTest (e2e.cli.cut) with PVG_BIN and PVG_TEST_TMP set; skips without ../shared/data.
"""
import hashlib
import json
import os
import resource
import signal
import subprocess
import tempfile
import unittest

from pvg_e2e import open_edges

PVG = os.environ.get("PVG_BIN", "pvg")
TMP = os.environ.get("PVG_TEST_TMP", tempfile.gettempdir())


def run(*args, file_limit=None):
    def limit():
        if file_limit is not None:  # a full disk: writes beyond file_limit bytes fail
            resource.setrlimit(resource.RLIMIT_FSIZE, (file_limit, file_limit))
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    return subprocess.run([PVG, *args], capture_output=True, text=True, timeout=300,
                          preexec_fn=limit)


def digest(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def locate(name):
    result = run("locate", name)
    return result.stdout.strip() if result.returncode == 0 else None


def top_stroke(path, y_world, x_range, centre, scale):
    """A left-to-right stroke at world height y on a 600x600 parallel top view."""
    camera = {"position": [centre[0], centre[1], centre[2] + 10 * scale], "focal_point": centre,
              "view_up": [0, 1, 0], "view_angle": 30, "parallel_projection": True,
              "parallel_scale": scale, "clipping_range": [0.1, 100 * scale],
              "window_size": [600, 600]}
    to_px = 300 / scale
    points = [[300 + (x - centre[0]) * to_px, 300 + (y_world - centre[1]) * to_px]
              for x in [x_range[0] + k * (x_range[1] - x_range[0]) / 20 for k in range(21)]]
    with open(path, "w") as f:
        json.dump({"camera": camera, "points": points, "closed": False}, f)


class CliCut(unittest.TestCase):
    def setUp(self):
        self.pepper = locate("pepper.ply")
        self.bunny = locate("bunny.ply")
        if not self.pepper or not self.bunny:
            self.skipTest("../shared/data is absent")
        self.work = tempfile.mkdtemp(dir=TMP, prefix="cli-cut-")

    def test_pepper_pieces_closed_volumes_add_up(self):
        stroke = os.path.join(self.work, "stroke.json")
        top_stroke(stroke, 10.0, (-40, 40), [0, 6, 23], 80)
        out, report = os.path.join(self.work, "pieces"), os.path.join(self.work, "r.json")
        result = run("cut", self.pepper, "--stroke", stroke, "--out", out, "--report", report)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(report) as f:
            r = json.load(f)
        self.assertGreaterEqual(len(r["pieces"]), 2)
        total = sum(p["volume"] for p in r["pieces"])
        self.assertAlmostEqual(total / r["source_volumes"][0], 1.0, delta=1e-6)
        self.assertEqual(sorted({p["side"] for p in r["pieces"]}), [-1, 1])
        for piece in r["pieces"]:
            self.assertTrue(piece["closed"])
            self.assertGreater(piece["cap_triangles"], 0)
            self.assertEqual(open_edges(os.path.join(out, piece["file"]))[1], 0)
        self.assertIn("cut", r["timings_ms"])

    def test_bunny_needs_its_holes_closed(self):
        stroke = os.path.join(self.work, "stroke.json")
        top_stroke(stroke, 0.12, (-0.12, 0.08), [-0.017, 0.11, -0.0015], 0.1)
        out = os.path.join(self.work, "bunny")
        refused = run("cut", self.bunny, "--stroke", stroke, "--out", out)
        self.assertEqual(refused.returncode, 2)
        self.assertEqual(len(refused.stderr.strip().splitlines()), 1)
        self.assertIn("not closed", refused.stderr)
        self.assertFalse(os.path.exists(out))
        closed = run("cut", self.bunny, "--close-holes", "--stroke", stroke, "--out", out)
        self.assertEqual(closed.returncode, 0, closed.stderr)
        self.assertGreaterEqual(len(os.listdir(out)), 2)

    def test_stroke_that_misses(self):
        stroke = os.path.join(self.work, "miss.json")
        top_stroke(stroke, 80.0, (-40, 40), [0, 6, 23], 80)  # above the top (y < 74.3)
        out = os.path.join(self.work, "miss")
        result = run("cut", self.pepper, "--stroke", stroke, "--out", out)
        self.assertEqual(result.returncode, 2)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1)
        self.assertIn("misses the model", result.stderr)
        self.assertFalse(os.path.exists(out))

    def assert_refused(self, result, needle):
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
        self.assertIn(needle, result.stderr)

    def test_outputs_checked_before_work(self):
        stroke = os.path.join(self.work, "stroke.json")
        top_stroke(stroke, 10.0, (-40, 40), [0, 6, 23], 80)
        out = os.path.join(self.work, "pieces")
        self.assert_refused(run("cut", self.pepper, "--stroke", stroke, "--out", out,
                                "--report", os.path.join(self.work, "r.txt")), "not a JSON file name")
        self.assert_refused(run("cut", self.pepper, "--stroke", stroke, "--out", stroke), "is a file")
        self.assert_refused(run("cut", self.pepper, "--stroke", stroke, "--out",
                                os.path.join(self.work, "missing", "pieces")), "does not exist")
        self.assertFalse(os.path.exists(out))
        # A piece of a first cut, cut again into the same folder, would be overwritten.
        first = run("cut", self.pepper, "--stroke", stroke, "--out", out)
        self.assertEqual(first.returncode, 0, first.stderr)
        inside = os.path.join(out, "piece-0.vtp")
        before = digest(inside)
        self.assert_refused(run("cut", inside, "--stroke", stroke, "--out", out + "/"), "holds the input")
        self.assertEqual(digest(inside), before)

    def test_earlier_pieces_that_would_stay_are_refused(self):
        stroke = os.path.join(self.work, "stroke.json")
        top_stroke(stroke, 10.0, (-40, 40), [0, 6, 23], 80)
        out = os.path.join(self.work, "pieces")
        os.mkdir(out)
        stale = os.path.join(out, "piece-99.vtp")
        with open(stale, "w") as f:
            f.write("an earlier cut")
        self.assert_refused(run("cut", self.pepper, "--stroke", stroke, "--out", out), "earlier cut")
        self.assertEqual(sorted(os.listdir(out)), ["piece-99.vtp"])

    def test_full_disk_writes_nothing(self):
        stroke = os.path.join(self.work, "stroke.json")
        top_stroke(stroke, 10.0, (-40, 40), [0, 6, 23], 80)
        out, report = os.path.join(self.work, "pieces"), os.path.join(self.work, "r.json")
        # Room for the report, not for a piece of the pepper (hundreds of kB).
        result = run("cut", self.pepper, "--stroke", stroke, "--out", out, "--report", report,
                     file_limit=16384)
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
        self.assertEqual(sorted(os.listdir(self.work)), ["stroke.json"],
                         "no folder, no piece, no report and no temporary")


if __name__ == "__main__":
    unittest.main()
