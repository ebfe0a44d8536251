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

The freeform stroke cut: Data/Knife/sphere-stroke.json's points sent as a Shift+left drag
(a knife script whose events hold "shift"); the stroke the studio saves (--save-knife-stroke)
replays in `pvg knife --stroke` to the studio's pieces, within 1 % of the original stroke's.
The game: --knife-target half with the slice; the score the panel shows (six decimals) and
the report's equal what `pvg knife --script REC --target TARGET` prints for the recording and
the target the studio saved; the same with the saved target given as a FILE. An unknown
target name exits 2 with one line and no PNG. The preview curve was drawn under the moving
knife and timed (the report's "preview").
"""
import json
import os
import re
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

    def knife(self, *args):
        pvg = os.environ.get("PVG_BIN")
        if not pvg or not os.path.exists(pvg):
            self.skipTest("PVG_BIN does not name the pvg binary")
        result = subprocess.run([pvg, "knife", SPHERE] + list(args), capture_output=True,
                                text=True, timeout=300)
        self.assertEqual(result.returncode, 0, result.stderr)
        return result

    def studio_report(self, name, *args):
        out = os.path.join(self.folder, name + ".png")
        report = os.path.join(self.folder, name + ".studio.json")
        result = self.run_studio(SPHERE, "--workflow", "knife", "--size", "1000x700",
                                 "--knife-report", report, "--screenshot", out, *args)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertTrue(os.path.exists(out))
        with open(report) as f:
            return json.load(f)

    def test_freeform_stroke(self):
        with open(os.path.join(KNIFE, "sphere-stroke.json")) as f:
            stroke = json.load(f)
        points = stroke["points"]
        events = [{"t": 0.0, "type": "press", "button": "left", "x": points[0][0],
                   "y": points[0][1], "shift": True}]
        for i, (x, y) in enumerate(points[1:]):
            events.append({"t": 0.02 * (i + 1), "type": "move", "x": x, "y": y, "shift": True})
        events.append({"t": 0.02 * len(points), "type": "release", "button": "left",
                       "x": points[-1][0], "y": points[-1][1], "shift": True})
        script = os.path.join(self.folder, "stroke-drag.json")
        with open(script, "w") as f:
            json.dump({"camera": stroke["camera"], "events": events}, f)
        saved = os.path.join(self.folder, "stroke.saved.json")
        studio = self.studio_report("stroke", "--knife-script", script,
                                    "--save-knife-stroke", saved)
        self.assertEqual(studio["cuts"], 1)
        self.assertEqual(studio["modes"], ["stroke"])
        self.assertTrue(all(p["closed"] for p in studio["pieces"]))
        self.assertAlmostEqual((studio["kept_volume"] + studio["discarded_volume"]) /
                               studio["original_volume"], 1.0, delta=1e-6)
        replay = os.path.join(self.folder, "stroke.replay.json")
        self.knife("--stroke", saved, "--report", replay)
        with open(replay) as f:
            replayed = json.load(f)
        self.assertEqual(replayed["mode"], "stroke")
        self.assertAlmostEqual(replayed["kept_volume"], studio["kept_volume"],
                               delta=1e-9 * studio["kept_volume"])
        self.assertAlmostEqual(replayed["discarded_volume"], studio["discarded_volume"],
                               delta=1e-9 * studio["kept_volume"])
        original = os.path.join(self.folder, "stroke.original.json")
        self.knife("--stroke", os.path.join(KNIFE, "sphere-stroke.json"), "--report", original)
        with open(original) as f:
            first = json.load(f)
        self.assertAlmostEqual(studio["kept_volume"] / first["kept_volume"], 1.0, delta=0.01)

    def panel_score(self, studio):
        found = re.search(r"Score: ([0-9.]+) after", studio["panel_game"])
        self.assertIsNotNone(found, studio["panel_game"])
        return float(found.group(1))

    def test_game_score_is_pvg_knifes(self):
        target = os.path.join(self.folder, "half.vtp")  # doubles: PLY rounds to floats
        recording = os.path.join(self.folder, "game.rec.json")
        studio = self.studio_report("game", "--knife-target", "half", "--save-knife-target",
                                    target, "--knife-script",
                                    os.path.join(KNIFE, "sphere-slice.json"),
                                    "--save-knife-script", recording)
        self.assertEqual(studio["target"], "half")
        self.assertAlmostEqual(studio["target_volume"] / studio["original_volume"], 0.5,
                               delta=0.01)
        self.assertGreater(studio["score"], 0.0)
        self.assertLessEqual(studio["score"], 1.0)
        self.assertTrue(os.path.exists(target))
        # The preview curve was drawn (and timed) while the knife moved.
        self.assertGreater(studio["preview"]["moves"], 0)
        result = self.knife("--script", recording, "--target", target)
        # pvg knife names the target in the line: "... with the target NAME): SCORE".
        printed = float(re.search(
            r"score \(intersection over union with the target[^)]*\): (\S+)",
            result.stdout).group(1))
        self.assertAlmostEqual(self.panel_score(studio), printed, delta=5e-7)
        self.assertAlmostEqual(studio["score"], printed, delta=1e-6 * printed)
        # The saved target as a FILE: the same score.
        again = self.studio_report("game-file", "--knife-target", target, "--knife-script",
                                   os.path.join(KNIFE, "sphere-slice.json"))
        self.assertAlmostEqual(self.panel_score(again), self.panel_score(studio), delta=5e-7)

    def test_unknown_target_is_one_line(self):
        out = os.path.join(self.folder, "target.png")
        result = self.run_studio(SPHERE, "--workflow", "knife", "--knife-target", "triangle",
                                 "--screenshot", out)
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
        self.assertIn("triangle", result.stderr)
        self.assertFalse(os.path.exists(out))

    def test_missing_script_is_one_line(self):
        out = os.path.join(self.folder, "missing.png")
        result = self.run_studio(SPHERE, "--workflow", "knife", "--knife-script",
                                 os.path.join(self.folder, "nothing.json"), "--screenshot", out)
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
        self.assertFalse(os.path.exists(out))


if __name__ == "__main__":
    unittest.main()
