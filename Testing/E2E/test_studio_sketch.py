# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""End to end: pvg-studio's sketch workflow replays, shows and records a sketch script.

  pvg-studio --workflow sketch --script Data/Sketch/torus.json --size 1000x700
             --screenshot OUT.png [--save-script REC.json]

must show the torus in the view (model pixels around the view's centre, background in its
hole); the script it records, replayed by `pvg sketch` (PVG_BIN), must give the same surface
figures as the original (voxels, components, Euler characteristic, genus), for the torus and
for the hollow sphere (create, deactivate, extrude, reactivate); a bad script (an unknown
operation, an undo with nothing to undo) exits 2 with one line on stderr and writes no PNG.

Run with /usr/bin/python3 under an X server (xvfb-run -a); the binaries come from
PVG_STUDIO_BIN and PVG_BIN, the source tree from PVG_SOURCE_DIR. Reads PNGs with vtkmodules
(never `import vtk`, which maps Debian's Qt5 VTK support in).
"""
import json
import math
import os
import shutil
import subprocess
import time
import unittest

import numpy as np
from pvg_e2e import StudioTestCase, read_png

SOURCE = os.environ.get("PVG_SOURCE_DIR") or os.path.dirname(
    os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SKETCH = os.path.join(SOURCE, "Data", "Sketch")
BACKGROUND = np.array([204, 214, 227])  # the canvas, 0.80 0.84 0.89 (pvgSketchWorkflow.cxx)
# The Create button's centre in the studio's window at WIDTH x HEIGHT (the sketch dock's layout;
# Xvfb with the default fonts).
CREATE_BUTTON = (798, 204)
WIDTH, HEIGHT = 1000, 700


def near(pixels, colour, tolerance=8):
    return np.abs(pixels - colour).sum(axis=2) < tolerance


def pending_colour(pixels):
    """Pixels of the pending strokes' orange, antialiased over the canvas included: red well
    above green and blue, where the canvas, the outline, the panel and the model are bluish or
    grey and the stroke overlay of a stroke being drawn is yellow (red near green)."""
    r, g, b = pixels[:, :, 0], pixels[:, :, 1], pixels[:, :, 2]
    return (r - g > 40) & (r - b > 60)


class StudioSketchTest(StudioTestCase):
    folder_prefix = "studio-sketch-"

    def studio(self, script, out, *args):
        return self.run_studio("--workflow", "sketch", "--script", script,
                               "--size", f"{WIDTH}x{HEIGHT}", *args, "--screenshot", out)

    def figures(self, script):
        pvg = os.environ.get("PVG_BIN")
        if not pvg or not os.path.exists(pvg):
            self.skipTest("PVG_BIN does not name the pvg binary")
        report = os.path.join(self.folder, os.path.basename(script) + ".report.json")
        result = subprocess.run([pvg, "sketch", script, "--report", report],
                                capture_output=True, text=True, timeout=300)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(report) as f:
            r = json.load(f)
        s = r["surface"]
        return (r["active_voxels"], r["deactivated_voxels"], s["components"],
                s["euler_characteristic"], s.get("genus"), s["closed"])

    def test_torus_shown_with_its_hole(self):
        out = os.path.join(self.folder, "torus.png")
        result = self.studio(os.path.join(SKETCH, "torus.json"), out)
        self.assertEqual(result.returncode, 0, result.stderr)
        pixels = read_png(out)
        # The view: the bounding box of the canvas colour (the dock is grey, not blue).
        ys, xs = np.nonzero(near(pixels, BACKGROUND))
        self.assertGreater(len(xs), 10000, "no canvas background in the screenshot")
        cx, cy = (xs.min() + xs.max()) // 2, (ys.min() + ys.max()) // 2
        h = ys.max() - ys.min()
        model = ~near(pixels, BACKGROUND, 24)
        hole = model[cy - h // 30:cy + h // 30, cx - h // 30:cx + h // 30]
        self.assertLess(hole.mean(), 0.05, "the torus's hole is not empty")
        # The ring: at a fifth of the view's height from the centre, in four directions.
        r, k = h // 5, h // 60
        for dx, dy in ((r, 0), (-r, 0), (0, r), (0, -r)):
            ring = model[cy + dy - k:cy + dy + k, cx + dx - k:cx + dx + k]
            self.assertGreater(ring.mean(), 0.95, f"no model at offset {dx}, {dy}")
        # And nothing far out (the cube's thin outline aside).
        self.assertLess(model[cy - h // 2 + 5:cy - int(h * 0.35), cx - 20:cx + 20].mean(), 0.05)

    def test_recording_replays_to_the_same_surface(self):
        for name in ("torus", "hollow-sphere"):
            with self.subTest(script=name):
                original = os.path.join(SKETCH, name + ".json")
                recorded = os.path.join(self.folder, name + "-recorded.json")
                out = os.path.join(self.folder, name + ".png")
                result = self.studio(original, out, "--save-script", recorded)
                self.assertEqual(result.returncode, 0, result.stderr)
                with open(original) as f, open(recorded) as g:
                    ops = [o["op"] for o in json.load(f)["operations"]]
                    self.assertEqual([o["op"] for o in json.load(g)["operations"]], ops)
                self.assertEqual(self.figures(recorded), self.figures(original))

    def test_bad_script_exits_2_without_png(self):
        cases = {
            "unknown": {"operations": [{"op": "fly"}]},
            "undo": {"size": 64, "operations": [{"op": "undo"}]},
        }
        for name, script in cases.items():
            with self.subTest(case=name):
                path = os.path.join(self.folder, name + ".json")
                with open(path, "w") as f:
                    json.dump(script, f)
                out = os.path.join(self.folder, name + ".png")
                result = self.studio(path, out)
                self.assertEqual(result.returncode, 2, result.stderr)
                lines = result.stderr.strip().splitlines()
                self.assertEqual(len(lines), 1, result.stderr)
                self.assertIn(name + ".json", lines[0])
                self.assertFalse(os.path.exists(out))

    def grab(self, window, name):
        out = os.path.join(self.folder, name)
        # PNG24: always RGB (ImageMagick writes a grey window as a one-channel PNG otherwise).
        subprocess.run(["import", "-window", window, "PNG24:" + out], check=True, timeout=30,
                       capture_output=True)
        return read_png(out)

    def test_drawn_contour_shows_as_pending_until_create_uses_it(self):
        """A closed contour drawn with the mouse (xdotool) stays drawn in the pending colour
        until Create uses it; then the model shows and the contour is gone."""
        for tool in ("xdotool", "import"):
            if not shutil.which(tool):
                self.skipTest(tool + " is not installed")
        if not os.environ.get("DISPLAY"):
            self.skipTest("no X display")
        env = dict(self.env, PVG_STUDIO_STATE_DIR=self.folder)  # no autosave left behind
        studio = subprocess.Popen([self.binary, "--workflow", "sketch",
                                   "--size", f"{WIDTH}x{HEIGHT}"], env=env,
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            # Searched again until found: other tests open and close windows on the same
            # display, and a window vanishing mid-search makes xdotool fail with no output
            # (seen once in a CI run at -j2).
            window = None
            deadline = time.time() + 90
            while window is None and time.time() < deadline:
                found = subprocess.run(["xdotool", "search", "--onlyvisible", "--pid",
                                        str(studio.pid)], capture_output=True, text=True,
                                       timeout=30)
                if found.stdout.split():
                    window = found.stdout.split()[-1]
                else:
                    time.sleep(0.5)
            self.assertIsNotNone(window, "the studio's window never showed")
            deadline = time.time() + 60
            while True:  # until the canvas is drawn
                pixels = self.grab(window, "start.png")
                ys, xs = np.nonzero(near(pixels, BACKGROUND))
                if len(xs) > 10000 or time.time() > deadline:
                    break
                time.sleep(1)
            self.assertGreater(len(xs), 10000, "no canvas in the window")
            self.assertEqual(pending_colour(pixels).sum(), 0)
            cx, cy = (xs.min() + xs.max()) // 2, (ys.min() + ys.max()) // 2
            r = (ys.max() - ys.min()) // 4
            moves = ["mousemove", "--window", window, str(cx + r), str(cy), "mousedown", "1"]
            for a in range(0, 365, 5):
                moves += ["mousemove", "--window", window,
                          str(int(cx + r * math.cos(math.radians(a)))),
                          str(int(cy + r * math.sin(math.radians(a)))), "sleep", "0.02"]
            subprocess.run(["xdotool", *moves, "mouseup", "1"], check=True, timeout=60)
            deadline = time.time() + 30
            while True:
                pending = pending_colour(self.grab(window, "pending.png"))
                if pending.sum() > 0.3 * 2 * math.pi * r or time.time() > deadline:
                    break
                time.sleep(1)
            # A line (vtkPVGSketchPendingStrokes: orange, 0.85 0.35 0.1) along the circle.
            self.assertGreater(pending.sum(), 0.3 * 2 * math.pi * r,
                               "the drawn contour is not shown as pending")
            # On the circle drawn, not elsewhere: the pending pixels lie about r from its centre.
            py, px = np.nonzero(pending)
            distance = np.hypot(px - cx, py - cy)
            self.assertLess(np.abs(distance - r).max(), 0.1 * r)
            subprocess.run(["xdotool", "mousemove", "--window", window, *map(str, CREATE_BUTTON),
                            "click", "1"], check=True, timeout=30)
            deadline = time.time() + 90
            while True:  # until the model shows where the contour was
                pixels = self.grab(window, "created.png")
                centre = ~near(pixels[cy - 10:cy + 10, cx - 10:cx + 10], BACKGROUND, 24)
                if centre.mean() > 0.95 or time.time() > deadline:
                    break
                time.sleep(1)
            self.assertGreater(centre.mean(), 0.95, "Create did not run on the contour")
            self.assertLess(pending_colour(pixels).sum(), 20, "the used contour still shows")
        finally:
            studio.kill()
            studio.wait(timeout=30)


if __name__ == "__main__":
    unittest.main()
