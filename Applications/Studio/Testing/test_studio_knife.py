# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""End to end: pvg-studio's Knife workflow cuts as a hand does and records what `pvg knife`
replays to the same pieces.

  pvg-studio Data/Knife/sphere.ply --workflow knife --knife-script SCRIPT --size 1000x700
             --save-knife-script REC.json --knife-report R.json --screenshot OUT.png

sends the script's gestures to the view as VTK mouse events (the style records them, the
live gestures cut); the studio's pieces must be closed, add up to the sphere's volume, and
equal (volumes to 1e-9 relative, closedness, kept flags) what `pvg knife --script REC.json`
(PVG_BIN) makes of the recording; the kept volume must be within 1 % of what the original
script gives (the positions are rescaled to the studio's view and rounded to pixels). For a
slice, a skin peel and a snick with its flap. A missing script exits 2 with one line and writes
no PNG.
"""
import json
import os
import subprocess
import sys
import unittest

sys.path.insert(0, os.path.join(os.environ.get("PVG_SOURCE_DIR", ""), "Testing", "E2E"))
from pvg_e2e import StudioTestCase  # noqa: E402

SOURCE = os.environ.get("PVG_SOURCE_DIR") or os.path.dirname(
    os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
KNIFE = os.path.join(SOURCE, "Data", "Knife")
SPHERE = os.path.join(KNIFE, "sphere.ply")


class StudioKnifeTest(StudioTestCase):
    folder_prefix = "studio-knife-"

    def replay(self, script, name):
        pvg = os.environ.get("PVG_BIN")
        if not pvg or not os.path.exists(pvg):
            self.skipTest("PVG_BIN does not name the pvg binary")
        report = os.path.join(self.folder, name + ".report.json")
        result = subprocess.run([pvg, "knife", SPHERE, "--script", script, "--report", report],
                                capture_output=True, text=True, timeout=300)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(report) as f:
            return json.load(f)

    def check(self, name):
        out = os.path.join(self.folder, name + ".png")
        recording = os.path.join(self.folder, name + ".rec.json")
        report = os.path.join(self.folder, name + ".studio.json")
        result = self.run_studio(SPHERE, "--workflow", "knife", "--knife-script",
                                 os.path.join(KNIFE, name + ".json"), "--size", "1000x700",
                                 "--save-knife-script", recording, "--knife-report", report,
                                 "--screenshot", out)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertTrue(os.path.exists(out))
        with open(report) as f:
            studio = json.load(f)
        self.assertGreaterEqual(studio["cuts"], 1)
        pieces = studio["pieces"]
        self.assertGreaterEqual(len(pieces), 2)
        self.assertTrue(all(p["closed"] for p in pieces))
        total = studio["kept_volume"] + studio["discarded_volume"]
        if not any(p["deformed"] for p in pieces):
            self.assertAlmostEqual(total / studio["original_volume"], 1.0, delta=1e-6)
        # The recording replays in pvg knife to the same pieces.
        replayed = self.replay(recording, name + ".rec")
        mine = sorted((p["kept"], round(p["volume"], 9)) for p in pieces)
        theirs = sorted((p["kept"], round(p["volume"], 9)) for p in replayed["pieces"])
        self.assertEqual(len(mine), len(theirs))
        for (k1, v1), (k2, v2) in zip(mine, theirs):
            self.assertEqual(k1, k2)
            self.assertAlmostEqual(v1, v2, delta=1e-9 * max(1.0, abs(v2)))
        self.assertTrue(all(p["closed"] for p in replayed["pieces"]))
        # And close to what the original gestures give (pixel rounding apart).
        original = self.replay(os.path.join(KNIFE, name + ".json"), name)
        self.assertAlmostEqual(studio["kept_volume"] / original["kept_volume"], 1.0, delta=0.01)
        return studio

    def test_slice(self):
        self.check("sphere-slice")

    def test_skin_peel(self):
        studio = self.check("sphere-peel")
        self.assertLess(studio["discarded_volume"], studio["kept_volume"])

    def test_flap(self):
        studio = self.check("sphere-flap")
        self.assertTrue(any(p["deformed"] for p in studio["pieces"]))

    def test_missing_script_is_one_line(self):
        out = os.path.join(self.folder, "missing.png")
        result = self.run_studio(SPHERE, "--workflow", "knife", "--knife-script",
                                 os.path.join(self.folder, "nothing.json"), "--screenshot", out)
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
        self.assertFalse(os.path.exists(out))


if __name__ == "__main__":
    unittest.main()
